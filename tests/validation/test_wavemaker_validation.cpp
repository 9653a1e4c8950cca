// Issue 16, point 2 (ctest label `validation`): examples/regular_waves2d.xml, a piston making
// regular waves of second order (Madsen 1971) in d = 0.1 m, T = 0.64 s, H = 0.04 m at
// dp = 4 mm (H/dp = 10), with a damping zone in front of the end wall.
//  - Over 4.5-8 s (steady state at the gauges: the reflection of the first waves from the
//    far end has come back by ~4.5 s) the three gauges 0.25, 0.30 and 0.38 m from the piston
//    face separate the incident and the reflected wave and fit the wavenumber
//    (post/wave_reflection.hpp, Mansard & Funke 1980).
//  - The incident height 2 a_I within 5 % of H (the figure); for a Stokes
//    second-order wave the crest-to-trough height is 2 a_1, the bound harmonic adding to
//    crest and trough alike.
//  - The mean zero up-crossing height at the first gauge within 5 % of H.
//  - The damping zone leaves a reflected wave below 10 % of the incident one (the issue's
//    figure); without it the end wall reflects all of it.
// The same case with waveorder 1 checks the linear transfer function on the first harmonic
// (its crest-to-trough height is not asserted: a first-order paddle also radiates a free
// second harmonic, which makes the height vary along the flume).
#include "solitary_wave_check.hpp"
#include "surge/post/wave_reflection.hpp"
#include "surge/solver/waves/regular_paddle.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>

using namespace surge;

namespace {
struct WaveFigures {
    post::IncidentReflected sep;
    double k_linear = 0, gauge_height = 0;
};

// The three gauges' records over the steady state, separated with the fitted wavenumber.
WaveFigures analyse(const std::filesystem::path& c) {
    const double depth = 0.1, T = 0.64, face = 0.1, t0 = 4.5, t1 = 8.0, H = 0.04;
    std::vector<post::WaveRecord> g;
    for (const char* name : {"x0.35", "x0.4", "x0.48"}) {
        const test::GaugeSeries s = test::read_gauge_csv(c / "out/gauges" / (std::string(name) + ".csv"), 1e9);
        post::WaveRecord r;
        r.x = std::stod(std::string(name).substr(1)) - face;
        r.t = s.t;
        r.eta = s.z;
        g.push_back(r);
    }
    WaveFigures f;
    if (g[0].t.size() < 1000 || g[0].t.back() < t1 - 0.01) {
        ADD_FAILURE() << c << ": gauge records too short";
        return f;
    }
    f.k_linear = solver::dispersion_wavenumber(2 * M_PI / T, depth, 9.81);
    f.sep = post::fit_wavenumber(g, T, f.k_linear, t0, t1);
    f.gauge_height = post::mean_wave_height(g[0], t0, t1);
    const post::IncidentReflected& r = f.sep;
    std::cout << "regular waves, " << c.string() << ": incident height " << 2 * r.incident << " m ("
              << 100 * (2 * r.incident / H - 1) << " % of H), reflected amplitude " << r.reflected
              << " m, K_r " << r.coefficient << ", k " << r.k << " rad/m (linear " << f.k_linear << ", "
              << 100 * (r.k / f.k_linear - 1) << " %), fit RMS " << r.rms_residual << " m over "
              << r.samples << " samples; mean wave height at x = 0.35 " << f.gauge_height << " m ("
              << 100 * (f.gauge_height / H - 1) << " % of H)\n";
    ::testing::Test::RecordProperty("incident_height_error_pct", std::to_string(100 * (2 * r.incident / H - 1)));
    ::testing::Test::RecordProperty("reflection_coefficient", std::to_string(r.coefficient));
    ::testing::Test::RecordProperty("gauge_height_error_pct", std::to_string(100 * (f.gauge_height / H - 1)));
    return f;
}
}  // namespace

TEST(WavemakerValidation, SecondOrderPistonMakesTheWaveAndTheDampingZoneAbsorbsIt) {
    // SURGE_REGULAR_WAVES_CASE=DIR analyses a finished run of examples/regular_waves2d.xml
    // (`surge gencase examples/regular_waves2d.xml DIR && surge run DIR`, ~11 min on 2 cores).
    test::TempDir d;
    const auto c = test::reused_or_new_run("SURGE_REGULAR_WAVES_CASE", d.path(), "regular_waves2d.xml", "");
    const double H = 0.04;
    const WaveFigures f = analyse(c);
    EXPECT_NEAR(2 * f.sep.incident, H, 0.05 * H);
    EXPECT_NEAR(f.gauge_height, H, 0.05 * H);
    EXPECT_LT(f.sep.coefficient, 0.10);
}

TEST(WavemakerValidation, FirstOrderPistonMakesTheFirstHarmonic) {
    // SURGE_REGULAR_WAVES1_CASE=DIR analyses a finished run of the case with waveorder 1.
    test::TempDir d;
    std::filesystem::path c;
    if (const char* reuse = std::getenv("SURGE_REGULAR_WAVES1_CASE"); reuse && *reuse) {
        c = reuse;
    } else {
        std::string xml = test::read_file(test::example("regular_waves2d.xml"));
        const std::string from = "<waveorder value=\"2\" />";
        ASSERT_NE(xml.find(from), std::string::npos);
        xml.replace(xml.find(from), from.size(), "<waveorder value=\"1\" />");
        test::write_file(d / "first_order.xml", xml);
        c = d / "case";
        auto r = test::run_surge("gencase '" + (d / "first_order.xml").string() + "' '" + c.string() + "'");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        r = test::run_surge("run '" + c.string() + "' --no-vtk");
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    const WaveFigures f = analyse(c);
    EXPECT_NEAR(2 * f.sep.incident, 0.04, 0.05 * 0.04);
    EXPECT_LT(f.sep.coefficient, 0.10);
}
