// Issue 16, point 2 (ctest label `validation`): a piston making regular waves at dp = 4 mm
// with H = 0.04 m (H/dp = 10, the issue's coarsest resolution) and a damping zone in front of
// the end wall, in two cases:
//  - examples/regular_waves2d.xml: d = 0.1 m, T = 0.64 s, kH/2 = 0.24, Ursell number 11, a
//    steep wave beyond second-order theory;
//  - examples/regular_waves2d_mild.xml: d = 0.148 m, T = 0.78 s, kH/2 = 0.16, Ursell 7.7.
// Over the steady state at the gauges (after the reflection of the first waves from the far
// end has come back) gauges 0.1 L and 0.25 L apart separate the incident and the reflected
// wave and fit the wavenumber (post/wave_reflection.hpp, Mansard & Funke 1980).
//  - The mean zero up-crossing (crest-to-trough) height within 5 % of H, the issue's figure.
//    For a Stokes second-order wave this is H at every gauge (the bound harmonic adds to
//    crest and trough alike); the first harmonic alone is not, once higher harmonics carry
//    part of the wave.
//  - The damping zone leaves a reflected wave below 10 % of the incident one (the issue's
//    figure); without it the end wall reflects all of it.
// The steep wave does not keep one height along the flume: measured with gauges every
// 0.02 m (the example's array, 0.06-0.76 m from the face), the height at one gauge runs from
// -5 % to +8 % of H and the first harmonic from -11 % to -5 %, in phase opposition to the
// second and third harmonics, with a period of about 0.5 m. Free harmonics beating against
// the bound ones do that; a free second harmonic of that size is a second-order error of the
// wavemaking, and both paddle orders give the same wave here (Madsen's correction is 0.3 %
// of the stroke at this kd), so it is not what Madsen's term removes. Whether it comes from
// what Madsen's theory leaves out (the local modes' second-order part, Schaffer 1996) or from
// the SPH paddle is not settled; nor does the observed period match the 0.385 m beat of a
// free second harmonic against the bound one, 2 pi / (k(2w) - 2k). So:
//  - SecondOrderPistonSteepWaveHeightAtEveryGauge holds each gauge of the array to the
//    issue's 5 %: it fails (up to +7.1 %), the miss stays visible;
//  - SecondOrderPistonSteepWave and FirstOrderPistonSteepWave measure what the wave is on
//    average over one period (the 25 gauges a0.30-a0.78, 0.2-0.68 m from the face): the mean
//    of their heights within 5 % of H; the incident first harmonic and the wavenumber fitted
//    over the array (Mansard & Funke) against the steady wave of height H in this water
//    computed to all orders (the stream-function wave of Rienecker & Fenton 1981, zero mean
//    mass flux as in a closed flume: scripts/stream_function_wave.py 0.1 0.64 0.04 gives
//    k = 11.505 rad/m, 2.9 % below the linear 11.851, and 2 a_1 = 0.9237 H; Fenton's 1985
//    fifth-order Stokes theory gives 11.510 and 0.9265), each nearer the stream-function
//    value than the linear one (within half their distance), so that the test says which
//    theory the wave follows; and the reflection below 10 %.
// A flap (examples/flap_waves2d.xml) makes the mild case's wave, hinged on the bed, with the
// same criteria. And an irregular sea (examples/irregular_waves2d.xml), its Hm0 at two gauges
// against the linear sea the paddle is driven for (the last test).
// The steep case with waveorder 1 checks the linear transfer function alone, with the same
// criteria. At kd = 1.185 Madsen's second-order stroke is 0.3 % of the first-order one (the
// correction changes sign near kd = 1.16), so there both orders make the same wave; the mild
// case (kd = 1.18) is in the same band. The case that tells the orders apart is shallower:
//  - examples/regular_waves2d_shallow.xml: d = 0.1 m, T = 0.87 s (kd = 0.80), H = 0.02 m at
//    dp = 2 mm (H/dp = 10), kH/2 = 0.08, Ursell 12, 36 gauges 0.2-0.9 m from the face. There a
//    first-order piston radiates a free second harmonic 40 % of the bound one (Madsen 1971),
//    and the two beat over 1.08 m; Madsen's stroke removes it. ShallowWave* below measure it
//    (see ShallowWaveFigures).
#include "solitary_wave_check.hpp"
#include "surge/core/case_file.hpp"
#include "surge/post/wave_harmonics.hpp"
#include "surge/post/wave_reflection.hpp"
#include "surge/solver/waves/piston_spectrum.hpp"
#include "surge/solver/waves/regular_paddle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

using namespace surge;

namespace {
struct WaveCase {
    double depth, period, t0, t1;
    std::vector<std::string> gauges;   // swl gauge names "xX", X the gauge's x
};
const WaveCase kSteep{0.1, 0.64, 4.5, 8.0, {"x0.35", "x0.4", "x0.48"}};
// The steep case's array: 25 gauges a0.30 ... a0.78, 0.2-0.68 m from the piston face (the
// example has 36, a0.16 ... a0.86).
// The names "aX.XX" of `count` gauges every 0.02 m from x = first (m).
std::vector<std::string> gauge_array(double first, int count) {
    std::vector<std::string> names;
    for (int i = 0; i < count; ++i) {
        char buf[16];
        std::snprintf(buf, sizeof buf, "a%.2f", first + 0.02 * i);
        names.push_back(buf);
    }
    return names;
}
std::vector<std::string> steep_array() { return gauge_array(0.30, 25); }
// The steady wave of height 0.04 m, period 0.64 s in 0.1 m of water (stream function, all
// orders; scripts/stream_function_wave.py 0.1 0.64 0.04): wavenumber and first harmonic.
constexpr double kSteepStreamK = 11.505, kSteepStreamFirstHarmonic = 0.9237;   // rad/m; 2 a_1 / H
const WaveCase kMild{0.148, 0.78, 6.0, 9.0, {"x0.45", "x0.53", "x0.65"}};
constexpr double kH = 0.04, kFace = 0.1;   // target height; the piston face at rest, x (m)

struct WaveFigures {
    post::IncidentReflected sep;
    double k_linear = 0, gauge_height = 0;
};

std::vector<post::WaveRecord> read_records(const std::filesystem::path& c, const std::vector<std::string>& names) {
    std::vector<post::WaveRecord> g;
    for (const std::string& name : names) {
        const test::GaugeSeries s = test::read_gauge_csv(c / "out/gauges" / (name + ".csv"), 1e9);
        post::WaveRecord r;
        r.x = std::stod(name.substr(1)) - kFace;
        r.t = s.t;
        r.eta = s.z;
        g.push_back(r);
    }
    return g;
}

// The gauges' records over the steady state, separated with the fitted wavenumber.
WaveFigures analyse(const std::filesystem::path& c, const WaveCase& w) {
    const std::vector<post::WaveRecord> g = read_records(c, w.gauges);
    WaveFigures f;
    if (g[0].t.size() < 1000 || g[0].t.back() < w.t1 - 0.01) {
        ADD_FAILURE() << c << ": gauge records too short";
        return f;
    }
    f.k_linear = solver::dispersion_wavenumber(2 * M_PI / w.period, w.depth, 9.81);
    f.sep = post::fit_wavenumber(g, w.period, f.k_linear, w.t0, w.t1);
    f.gauge_height = post::mean_wave_height(g[0], w.t0, w.t1);
    const post::IncidentReflected& r = f.sep;
    std::cout << "regular waves, " << c.string() << ": mean wave height at " << w.gauges[0] << " "
              << f.gauge_height << " m (" << 100 * (f.gauge_height / kH - 1) << " % of H); first harmonic "
              << "incident 2 a_I = " << 2 * r.incident << " m (" << 100 * (2 * r.incident / kH - 1)
              << " % of H), reflected " << r.reflected << " m, K_r " << r.coefficient << "; k " << r.k
              << " rad/m (linear " << f.k_linear << ", " << 100 * (r.k / f.k_linear - 1) << " %), fit RMS "
              << r.rms_residual << " m over " << r.samples << " samples\n";
    ::testing::Test::RecordProperty("gauge_height_error_pct", std::to_string(100 * (f.gauge_height / kH - 1)));
    ::testing::Test::RecordProperty("incident_first_harmonic_error_pct", std::to_string(100 * (2 * r.incident / kH - 1)));
    ::testing::Test::RecordProperty("reflection_coefficient", std::to_string(r.coefficient));
    return f;
}

// The issue's two figures: the height at the first gauge within 5 % of H, the reflected wave
// below 10 % of the incident one.
void expect_issue_targets(const WaveFigures& f) {
    EXPECT_NEAR(f.gauge_height, kH, 0.05 * kH);
    EXPECT_LT(f.sep.coefficient, 0.10);
}

// gencase + run of an example with one text replaced (nothing replaced when `from` is empty),
// or the finished run named by the environment variable `env`.
std::filesystem::path run_variant(const char* env, const test::TempDir& d, const std::string& example,
                                  const std::string& from, const std::string& to) {
    if (const char* reuse = std::getenv(env); reuse && *reuse) return reuse;
    std::string xml = test::read_file(test::example(example));
    if (!from.empty()) {
        EXPECT_NE(xml.find(from), std::string::npos) << from;
        if (xml.find(from) != std::string::npos) xml.replace(xml.find(from), from.size(), to);
    }
    test::write_file(d / "case.xml", xml);
    const auto c = d / "case";
    auto r = test::run_surge("gencase '" + (d / "case.xml").string() + "' '" + c.string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    r = test::run_surge("run '" + c.string() + "' --no-vtk");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return c;
}

// The steep case over its array (see the top): the mean of the 25 gauges' heights within 5 %
// of H; the incident first harmonic and the wavenumber fitted over the array (Mansard &
// Funke) within half the distance between the stream-function and the linear values; the
// reflection below 10 %. The single gauges' heights are reported here and asked by
// SecondOrderPistonSteepWaveHeightAtEveryGauge.
void expect_steep_array_targets(const std::filesystem::path& c) {
    const std::vector<post::WaveRecord> g = read_records(c, steep_array());
    ASSERT_GE(g[0].t.size(), 1000u) << c << ": gauge records too short";
    ASSERT_GE(g[0].t.back(), kSteep.t1 - 0.01) << c << ": gauge records too short";
    double sum = 0, lo = 1e300, hi = -1e300;
    for (const post::WaveRecord& r : g) {
        const double h = post::mean_wave_height(r, kSteep.t0, kSteep.t1);
        sum += h, lo = std::min(lo, h), hi = std::max(hi, h);
    }
    const double mean_height = sum / double(g.size());
    const double k_linear = solver::dispersion_wavenumber(2 * M_PI / kSteep.period, kSteep.depth, 9.81);
    const post::IncidentReflected r = post::fit_wavenumber(g, kSteep.period, k_linear, kSteep.t0, kSteep.t1);
    std::cout << "steep regular waves, " << c.string() << ", array of " << g.size() << " gauges " << g.front().x
              << "-" << g.back().x << " m from the face: mean height " << mean_height << " m ("
              << 100 * (mean_height / kH - 1) << " % of H), single gauges " << 100 * (lo / kH - 1) << " to "
              << 100 * (hi / kH - 1) << " %; incident first harmonic 2 a_I = " << 2 * r.incident << " m ("
              << 2 * r.incident / kH << " H; stream function " << kSteepStreamFirstHarmonic << " H), K_r "
              << r.coefficient << "; k " << r.k << " rad/m (stream function " << kSteepStreamK << ", linear "
              << k_linear << "), fit RMS " << r.rms_residual << " m\n";
    ::testing::Test::RecordProperty("array_mean_height_error_pct", std::to_string(100 * (mean_height / kH - 1)));
    ::testing::Test::RecordProperty("array_single_gauge_height_min_pct", std::to_string(100 * (lo / kH - 1)));
    ::testing::Test::RecordProperty("array_single_gauge_height_max_pct", std::to_string(100 * (hi / kH - 1)));
    ::testing::Test::RecordProperty("reflection_coefficient", std::to_string(r.coefficient));
    EXPECT_NEAR(mean_height, kH, 0.05 * kH);
    EXPECT_LT(r.coefficient, 0.10);
    EXPECT_NEAR(2 * r.incident / kH, kSteepStreamFirstHarmonic, 0.5 * (1 - kSteepStreamFirstHarmonic));
    EXPECT_NEAR(r.k, kSteepStreamK, 0.5 * std::abs(k_linear - kSteepStreamK));
}
}  // namespace

// SURGE_REGULAR_WAVES_CASE=DIR analyses a finished run of examples/regular_waves2d.xml
// (`surge gencase examples/regular_waves2d.xml DIR && surge run DIR`, 11 min on 2 cores in the run of docs/waves.md, 17 min on a slower day).
TEST(WavemakerValidation, SecondOrderPistonSteepWave) {
    test::TempDir d;
    expect_steep_array_targets(run_variant("SURGE_REGULAR_WAVES_CASE", d, "regular_waves2d.xml", "", ""));
}

// The issue's figure at every gauge of the array (see the top): the steep wave misses it
// where its harmonics add up (+7.1 % at 0.20 m from the face, measured). The same run as
// SecondOrderPistonSteepWave (SURGE_REGULAR_WAVES_CASE).
TEST(WavemakerValidation, SecondOrderPistonSteepWaveHeightAtEveryGauge) {
    test::TempDir d;
    const auto c = run_variant("SURGE_REGULAR_WAVES_CASE", d, "regular_waves2d.xml", "", "");
    for (const post::WaveRecord& r : read_records(c, steep_array())) {
        const double h = post::mean_wave_height(r, kSteep.t0, kSteep.t1);
        EXPECT_NEAR(h, kH, 0.05 * kH) << "gauge " << r.x << " m from the face: " << 100 * (h / kH - 1) << " % of H";
    }
}

// SURGE_REGULAR_WAVES_MILD_CASE=DIR: a finished run of examples/regular_waves2d_mild.xml (~26 min).
TEST(WavemakerValidation, SecondOrderPistonMildWave) {
    test::TempDir d;
    const WaveFigures f = analyse(run_variant("SURGE_REGULAR_WAVES_MILD_CASE", d, "regular_waves2d_mild.xml", "", ""), kMild);
    expect_issue_targets(f);
}

// SURGE_REGULAR_WAVES1_CASE=DIR: a finished run of regular_waves2d.xml with waveorder 1.
TEST(WavemakerValidation, FirstOrderPistonSteepWave) {
    test::TempDir d;
    expect_steep_array_targets(run_variant("SURGE_REGULAR_WAVES1_CASE", d, "regular_waves2d.xml",
                                           "<waveorder value=\"2\" />", "<waveorder value=\"1\" />"));
}

// SURGE_FLAP_WAVES_CASE=DIR: a finished run of examples/flap_waves2d.xml (69 min on 2 cores
// shared with builds; the mild piston case, of the same size, takes ~26 min alone), the mild case's wave
// (d = 0.148 m, T = 0.78 s, H = 0.04 m) from a flap hinged on the bed, first order: the
// flap's transfer function (waves/paddle_transfer.hpp) sets the stroke, so the height at the
// gauge checks it as the piston cases check Biesel's.
TEST(WavemakerValidation, FlapMildWave) {
    test::TempDir d;
    const WaveFigures f = analyse(run_variant("SURGE_FLAP_WAVES_CASE", d, "flap_waves2d.xml", "", ""), kMild);
    expect_issue_targets(f);
}

// examples/irregular_waves2d.xml: a JONSWAP sea, Hs = 0.04 m (Hs/dp = 10), Tp = 1 s, d = 0.148 m,
// first order. Over 3-8 s (after the 2 s ramp and the sea's front), at gauges 0.35 and 0.5 m
// from the piston face, Hm0 = 4 std(eta) of the record is compared with Hm0 of the linear sea
// the paddle is driven for (IrregularPaddle::elevation at the gauge, same times): the same
// realisation over the same window, so the difference is the wavemaker's and the flume's, not
// the sea's sampling variability (7 peak periods alone would scatter Hm0 by ~10 %). The
// issue's figure: 5 %. SURGE_IRREGULAR_WAVES_CASE=DIR: a finished run (~20 min on 2 cores).
TEST(WavemakerValidation, IrregularPistonHm0AtTheGauges) {
    test::TempDir d;
    const auto c = run_variant("SURGE_IRREGULAR_WAVES_CASE", d, "irregular_waves2d.xml", "", "");
    const CaseModel m = read_case_file((c / "case.h5").string());
    ASSERT_EQ(m.spectrum_pistons.size(), 1u);
    const solver::IrregularPaddle paddle = solver::irregular_paddle(m.spectrum_pistons[0], 9.81);
    const double t0 = 3.0, t1 = 8.0, hs = m.spectrum_pistons[0].waveheight;
    for (const char* name : {"x0.45", "x0.6"}) {
        const test::GaugeSeries g = test::read_gauge_csv(c / "out/gauges" / (std::string(name) + ".csv"), 1e9);
        ASSERT_FALSE(g.t.empty()) << name;
        ASSERT_GE(g.t.back(), t1 - 0.02) << name << ": record too short";
        const double x = std::stod(std::string(name).substr(1)) - kFace;
        double n = 0, s1 = 0, s2 = 0, q1 = 0, q2 = 0;
        for (std::size_t i = 0; i < g.t.size(); ++i) {
            if (g.t[i] < t0 || g.t[i] > t1) continue;
            const double th = paddle.elevation(g.t[i], x);
            n += 1, s1 += g.z[i], s2 += g.z[i] * g.z[i], q1 += th, q2 += th * th;
        }
        const double measured = 4 * std::sqrt(s2 / n - (s1 / n) * (s1 / n));
        const double theory = 4 * std::sqrt(q2 / n - (q1 / n) * (q1 / n));
        std::cout << "irregular waves, gauge " << name << ": Hm0 " << measured << " m, the linear sea's " << theory
                  << " m over " << t0 << "-" << t1 << " s (" << 100 * (measured / theory - 1) << " %); Hs " << hs
                  << " m\n";
        ::testing::Test::RecordProperty(std::string("hm0_error_pct_") + name, std::to_string(100 * (measured / theory - 1)));
        EXPECT_NEAR(measured, theory, 0.05 * theory) << name;
    }
}

namespace {
// examples/regular_waves2d_shallow.xml: the steady state over its array of 36 gauges
// a0.30 ... a1.00 (0.2-0.9 m from the face) is 4.4 s to three periods later: by 4.4 s the
// free second harmonic, which travels at its group velocity (0.37 m/s), has crossed the
// array since the 2-period ramp (1.74 s) ended.
constexpr double kShallowDepth = 0.1, kShallowPeriod = 0.87, kShallowH = 0.02;
constexpr double kShallowT0 = 4.4, kShallowT1 = 4.4 + 3 * kShallowPeriod;
std::vector<std::string> shallow_array() { return gauge_array(0.30, 36); }

// Second-order wavemaker theory for the case (Madsen 1971; regular_paddle.hpp):
//  - the bound harmonic of Stokes' wave, a_2b = (k H^2 / 16) cosh(kd) (2 + cosh 2kd) / sinh^3(kd);
//  - the free second harmonic of a first-order piston, a_2f = m1(k2 d) X2: Madsen's stroke
//    X2 sin(2 w t) is the motion meant to radiate the opposite free wave, and linear
//    wavemaker theory says it radiates m1(k2 d) X2, m1 the piston's transfer function at 2w,
//    k2 the free wave's wavenumber (w2 = 2w): 0.702 mm. (Madsen's X2 comes from a
//    depth-integrated flux balance; read with that balance, the free wave would be
//    k2 d X2 = 0.873 mm. The tests take the smaller value, the stricter for second order.)
struct MadsenWaves {
    double k = 0, k_free = 0, bound = 0, free_first_order = 0;
};
MadsenWaves madsen_shallow() {
    solver::RegularWaveParams p;
    p.depth = kShallowDepth, p.height = kShallowH, p.period = kShallowPeriod, p.order = 2;
    const solver::RegularPaddle paddle(p);
    MadsenWaves m;
    m.k = paddle.k();
    const double kd = m.k * kShallowDepth;
    m.bound = m.k * kShallowH * kShallowH / 16 * std::cosh(kd) * (2 + std::cosh(2 * kd)) / std::pow(std::sinh(kd), 3);
    m.k_free = solver::dispersion_wavenumber(2 * paddle.omega(), kShallowDepth, 9.81);
    m.free_first_order = solver::piston_transfer(m.k_free * kShallowDepth) * paddle.second_amplitude();
    return m;
}

struct ShallowWaveFigures {
    MadsenWaves theory = madsen_shallow();
    post::SecondHarmonicWaves second;
    post::IncidentReflected sep;
    double lowest = 0, highest = 0;   // single gauges' mean heights, m
};

// Over the array: each gauge's mean zero up-crossing height; the second harmonic split into
// bound and free waves (post/wave_harmonics.hpp); the incident and reflected first harmonic.
ShallowWaveFigures analyse_shallow(const std::filesystem::path& c, const char* order) {
    ShallowWaveFigures f;
    const std::vector<post::WaveRecord> g = read_records(c, shallow_array());
    if (g[0].t.empty() || g[0].t.back() < kShallowT1 - 0.01) {
        ADD_FAILURE() << c << ": gauge records too short";
        return f;
    }
    f.lowest = 1e300, f.highest = -1e300;
    for (const post::WaveRecord& r : g) {
        const double h = post::mean_wave_height(r, kShallowT0, kShallowT1);
        f.lowest = std::min(f.lowest, h), f.highest = std::max(f.highest, h);
    }
    const MadsenWaves& m = f.theory;
    f.second = post::bound_and_free_second_harmonic(g, kShallowPeriod, m.k_free, kShallowT0, kShallowT1);
    f.sep = post::fit_wavenumber(g, kShallowPeriod, m.k, kShallowT0, kShallowT1);
    std::cout << "shallow regular waves, waveorder " << order << ", " << c.string() << ": single gauges' heights "
              << 100 * (f.lowest / kShallowH - 1) << " to " << 100 * (f.highest / kShallowH - 1)
              << " % of H; second harmonic bound " << 1e3 * f.second.bound << " mm (Stokes " << 1e3 * m.bound
              << "), free " << 1e3 * f.second.free << " mm (first-order piston, Madsen: " << 1e3 * m.free_first_order
              << "; second order: 0), c_2 fit RMS " << 1e3 * f.second.rms_residual << " mm; k from the phase "
              << f.second.k << " rad/m (linear " << m.k << "); incident first harmonic 2 a_I " << 2 * f.sep.incident
              << " m, K_r " << f.sep.coefficient << "\n";
    ::testing::Test::RecordProperty("single_gauge_height_min_pct", std::to_string(100 * (f.lowest / kShallowH - 1)));
    ::testing::Test::RecordProperty("single_gauge_height_max_pct", std::to_string(100 * (f.highest / kShallowH - 1)));
    ::testing::Test::RecordProperty("bound_second_harmonic_mm", std::to_string(1e3 * f.second.bound));
    ::testing::Test::RecordProperty("free_second_harmonic_mm", std::to_string(1e3 * f.second.free));
    ::testing::Test::RecordProperty("reflection_coefficient", std::to_string(f.sep.coefficient));
    return f;
}

// The steady wave of height 0.02 m, period 0.87 s in 0.1 m of water to all orders
// (scripts/stream_function_wave.py 0.1 0.87 0.02): its second harmonic, 5 % below Stokes'
// second-order 1.747 mm.
constexpr double kShallowStreamSecondHarmonic = 1.6643e-3;   // m

// What both orders share: the bound harmonic within 15 % of Stokes' second-order one and
// within 10 % of the steady wave's of all orders (it goes as H^2, so the issue's 5 % on H
// is 10 % on it; Stokes' second order misses the all-order value by 5 % more), and the
// damping zone's reflection below 10 %.
void expect_shallow_common(const ShallowWaveFigures& f) {
    EXPECT_NEAR(f.second.bound, f.theory.bound, 0.15 * f.theory.bound);
    EXPECT_NEAR(f.second.bound, kShallowStreamSecondHarmonic, 0.10 * kShallowStreamSecondHarmonic);
    EXPECT_LT(f.sep.coefficient, 0.10);
}
}  // namespace

// SURGE_SHALLOW_WAVES_CASE=DIR: a finished run of examples/regular_waves2d_shallow.xml
// (1 h 18 min with 1 thread). Second order: a free second harmonic nearer none
// than the first-order one (below half of it).
TEST(WavemakerValidation, SecondOrderPistonShallowWaveHasNoFreeHarmonic) {
    test::TempDir d;
    const ShallowWaveFigures f = analyse_shallow(run_variant("SURGE_SHALLOW_WAVES_CASE", d, "regular_waves2d_shallow.xml", "", ""), "2");
    EXPECT_LT(f.second.free, 0.5 * f.theory.free_first_order);
    expect_shallow_common(f);
}

// The issue's 5 % of H at every gauge of the array, for the second-order wave. The same run
// as SecondOrderPistonShallowWaveHasNoFreeHarmonic (SURGE_SHALLOW_WAVES_CASE).
TEST(WavemakerValidation, SecondOrderPistonShallowWaveHeightAtEveryGauge) {
    test::TempDir d;
    const auto c = run_variant("SURGE_SHALLOW_WAVES_CASE", d, "regular_waves2d_shallow.xml", "", "");
    for (const post::WaveRecord& r : read_records(c, shallow_array())) {
        const double h = post::mean_wave_height(r, kShallowT0, kShallowT1);
        EXPECT_NEAR(h, kShallowH, 0.05 * kShallowH) << "gauge " << r.x << " m from the face: " << 100 * (h / kShallowH - 1) << " % of H";
    }
}

// SURGE_SHALLOW_WAVES1_CASE=DIR: the same case with waveorder 1, whose free second harmonic
// is Madsen's: nearer his a_2f than none (within half of it).
TEST(WavemakerValidation, FirstOrderPistonShallowWaveRadiatesMadsensFreeHarmonic) {
    test::TempDir d;
    const ShallowWaveFigures f = analyse_shallow(run_variant("SURGE_SHALLOW_WAVES1_CASE", d, "regular_waves2d_shallow.xml",
                                                             "<waveorder value=\"2\" />", "<waveorder value=\"1\" />"), "1");
    EXPECT_NEAR(f.second.free, f.theory.free_first_order, 0.5 * f.theory.free_first_order);
    expect_shallow_common(f);
}
