// Irregular waves (waves/wave_spectrum.hpp, waves/irregular_paddle.hpp): the two spectra
// hold m0 = Hs^2/16 and peak at fp; the discretised sea has Hm0 = Hs exactly, with its
// frequencies where the grid puts them and phases from the seed; each component is driven
// through the same transfer function and phase convention as the validated regular paddle
// (a one-component sea is the regular paddle to rounding); the velocity is the displacement's
// rate; autofit starts the paddle at a zero of its series.
#include "surge/solver/waves/irregular_paddle.hpp"
#include "surge/solver/waves/regular_paddle.hpp"
#include "surge/solver/waves/wave_spectrum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

using namespace surge::solver;

namespace {
constexpr double kPi = 3.14159265358979323846;

// m0 by the trapezoidal rule over (0, 30 fp] in 300,000 steps: the integrand vanishes faster
// than any power at 0 and its tail beyond 30 fp holds (1/30)^4 / 4 ~ 3e-7 of m0.
double m0_of(const SeaState& sea) {
    const Spectrum s(sea);
    const double fp = 1 / sea.tp, h = 30 * fp / 300000;
    double m0 = 0;
    for (int i = 1; i <= 300000; ++i) m0 += h * s.density(i * h) * (i == 300000 ? 0.5 : 1.0);
    return m0;
}

SeaState jonswap() {
    SeaState s;
    s.shape = SpectrumShape::Jonswap;
    s.hs = 0.04;
    s.tp = 0.8;
    s.gamma = 3.3;
    return s;
}
}  // namespace

TEST(WaveSpectrum, BothSpectraHoldHsSquaredOver16AndPeakAtFp) {
    SeaState pm = jonswap();
    pm.shape = SpectrumShape::PiersonMoskowitz;
    for (const SeaState& sea : {pm, jonswap()}) {
        EXPECT_NEAR(m0_of(sea), sea.hs * sea.hs / 16, 1e-4 * sea.hs * sea.hs / 16);
        const Spectrum spec(sea);
        double best = 0, fbest = 0;
        for (double f = 0.5; f < 3; f += 1e-4)
            if (spec.density(f) > best) best = spec.density(f), fbest = f;
        EXPECT_NEAR(fbest, 1 / sea.tp, 2e-4);
    }
    // gamma 1 is Pierson-Moskowitz; gamma 3.3 makes the peak 3.3 C(3.3) times PM's, C < 1.
    SeaState flat = jonswap();
    flat.gamma = 1;
    const Spectrum spm(pm), sflat(flat), sj(jonswap());
    EXPECT_NEAR(sflat.density(1.7), spm.density(1.7), 1e-6 * spm.density(1.7));
    const double ratio = sj.density(1.25) / spm.density(1.25);
    EXPECT_GT(ratio, 1.5);
    EXPECT_LT(ratio, 3.3);
    EXPECT_THROW(Spectrum(SeaState{}), std::invalid_argument);
}

TEST(WaveSpectrum, DiscreteSeaHasHsAndItsGrid) {
    const SeaState sea = jonswap();
    const double fp = 1 / sea.tp, df = 2.5 * fp / 42;
    const auto reg = discretise(sea, 42, SpectrumGrid::Regular, 7);
    const auto ran = discretise(sea, 42, SpectrumGrid::Random, 7);
    ASSERT_EQ(reg.size(), 42u);
    for (const auto* c : {&reg, &ran}) {
        double m0 = 0;
        for (const auto& w : *c) m0 += 0.5 * w.amplitude * w.amplitude;
        EXPECT_NEAR(4 * std::sqrt(m0), sea.hs, 1e-12);
    }
    for (std::size_t i = 0; i < 42; ++i) {
        EXPECT_NEAR(reg[i].frequency, 0.5 * fp + (i + 0.5) * df, 1e-12);
        EXPECT_GE(ran[i].frequency, 0.5 * fp + i * df - 1e-12);
        EXPECT_LT(ran[i].frequency, 0.5 * fp + (i + 1) * df);
        EXPECT_GE(reg[i].phase, 0);
        EXPECT_LT(reg[i].phase, 2 * kPi);
    }
    // fp lies in band 8 (fp/2 + 8.4 df), whose centre is at 1.006 fp: the largest component.
    const auto top = std::max_element(reg.begin(), reg.end(), [](auto& a, auto& b) { return a.amplitude < b.amplitude; });
    EXPECT_EQ(top - reg.begin(), 8);
    // The seed decides the phases, and only the seed.
    const auto again = discretise(sea, 42, SpectrumGrid::Random, 7), other = discretise(sea, 42, SpectrumGrid::Random, 8);
    EXPECT_EQ(again[13].phase, ran[13].phase);
    EXPECT_EQ(again[13].frequency, ran[13].frequency);
    EXPECT_NE(other[13].phase, ran[13].phase);
    EXPECT_THROW(discretise(sea, 0, SpectrumGrid::Regular, 1), std::invalid_argument);
}

// One component of amplitude a, frequency f and phase phi is the regular paddle of height
// 2a, period 1/f and phase phi: both write X = S/2 sin(w tau + phi) with S = H / m1(kd), and
// eta = H/2 cos(w tau + phi - k x). The regular paddle is validated against the flume
// (tests/validation/test_wavemaker_validation.cpp); equality here carries that over.
TEST(IrregularPaddle, OneComponentIsTheRegularPaddle) {
    const double d = 0.1, f = 1.4, a = 0.015, phi = 0.7;
    IrregularWaveParams p;
    p.depth = d;
    p.start = 0.2;
    const IrregularPaddle irr({{f, a, phi}}, p);
    RegularWaveParams r;
    r.depth = d;
    r.height = 2 * a;
    r.period = 1 / f;
    r.phase = phi;
    r.start = 0.2;
    const RegularPaddle reg(r);
    EXPECT_NEAR(irr.stroke_amplitude(0), reg.first_amplitude(), 1e-15);
    EXPECT_NEAR(irr.wavenumber(0), reg.k(), 1e-12 * reg.k());
    for (double t : {0.1, 0.25, 0.9, 3.3}) {
        EXPECT_NEAR(irr.displacement(t), reg.displacement(t), 1e-15) << t;
        EXPECT_NEAR(irr.velocity(t), reg.velocity(t), 1e-14) << t;
        EXPECT_NEAR(irr.elevation(t, 0.37), reg.elevation(t, 0.37), 1e-15) << t;
    }
}

TEST(IrregularPaddle, VelocityIsTheRateAndAutofitStartsAtRest) {
    IrregularWaveParams p;
    p.depth = 0.1;
    p.start = 0.5;
    p.ramp_time = 2;
    p.gain = 1.1;
    p.serieini = 3;
    p.autofit = true;
    const IrregularPaddle paddle(discretise(jonswap(), 30, SpectrumGrid::Random, 4), p);
    double smax = 0;
    for (std::size_t i = 0; i < 30; ++i) smax += paddle.stroke_amplitude(i);
    for (double t : {0.7, 1.9, 2.6, 4.0, 9.1}) {
        const double e = 1e-6;
        const double rate = (paddle.displacement(t + e) - paddle.displacement(t - e)) / (2 * e);
        EXPECT_NEAR(paddle.velocity(t), rate, 1e-6 * smax) << t;
    }
    // autofit: serieini moved to a zero of the series, within two of the longest periods.
    EXPECT_GE(paddle.series_start(), 3.0);
    EXPECT_LE(paddle.series_start(), 3.0 + 2 / (0.5 / 0.8));
    IrregularWaveParams no_ramp = p;
    no_ramp.ramp_time = 0;
    const IrregularPaddle sharp(discretise(jonswap(), 30, SpectrumGrid::Random, 4), no_ramp);
    EXPECT_LT(std::abs(sharp.displacement(0.5 + 1e-9)), 1e-9 * smax * 1e3);
    EXPECT_EQ(paddle.displacement(0.4), 0.0);   // before start
    IrregularWaveParams bad = p;
    bad.depth = 0;
    EXPECT_THROW(IrregularPaddle(discretise(jonswap(), 3, SpectrumGrid::Regular, 1), bad), std::invalid_argument);
}
