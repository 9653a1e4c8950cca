// Incident/reflected separation from gauges (post/wave_reflection.hpp) on synthetic records
// whose answer is known: a partial standing wave with bound second harmonics, the wavenumber
// found from three gauges, and the mean zero up-crossing height.
#include "surge/post/wave_reflection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace surge::post;

namespace {
// Incident a_I (phase 0.3), reflected a_R (phase 0.7), a bound second harmonic b, a mean m;
// sampled every 5 ms over 0-8 s.
WaveRecord synthetic(double x, double aI, double aR, double b, double m, double T, double k) {
    WaveRecord g;
    g.x = x;
    const double w = 2 * M_PI / T;
    for (int i = 0; i <= 1600; ++i) {
        const double t = 0.005 * i;
        g.t.push_back(t);
        g.eta.push_back(m + aI * std::cos(w * t - k * x + 0.3) + aR * std::cos(w * t + k * x + 0.7) +
                        b * std::cos(2 * w * t - 2 * k * x + 0.1));
    }
    return g;
}
}  // namespace

TEST(WaveReflection, RecoversIncidentAndReflectedAmplitudes) {
    const double T = 0.64, k = 12.1;
    const std::vector<WaveRecord> g = {synthetic(0.25, 0.02, 0.003, 0.004, 0.1003, T, k),
                                       synthetic(0.41, 0.02, 0.003, 0.004, 0.1001, T, k)};
    const IncidentReflected r = separate_incident_reflected(g, T, k, 4.5, 8.0);
    EXPECT_NEAR(r.incident, 0.02, 1e-9);
    EXPECT_NEAR(r.reflected, 0.003, 1e-9);
    EXPECT_NEAR(r.coefficient, 0.15, 1e-7);
    EXPECT_LT(r.rms_residual, 1e-9);
    EXPECT_EQ(r.samples, 2 * 701);
}

TEST(WaveReflection, ThreeGaugesFindTheWavenumber) {
    // The records' k is 6 % below the guess (a steep wave's amplitude dispersion). With the
    // guess the separation gets the reflection wrong; with the fitted k it is exact.
    const double T = 0.64, k = 11.4, guess = 12.1;
    const std::vector<WaveRecord> g = {synthetic(0.25, 0.02, 0.001, 0.004, 0, T, k),
                                       synthetic(0.30, 0.02, 0.001, 0.004, 0, T, k),
                                       synthetic(0.38, 0.02, 0.001, 0.004, 0, T, k)};
    EXPECT_GT(std::abs(separate_incident_reflected(g, T, guess, 4.5, 8.0).coefficient - 0.05), 0.01);
    const IncidentReflected r = fit_wavenumber(g, T, guess, 4.5, 8.0);
    EXPECT_NEAR(r.k, k, 1e-6 * k);
    EXPECT_NEAR(r.incident, 0.02, 1e-8);
    EXPECT_NEAR(r.coefficient, 0.05, 1e-6);
    EXPECT_THROW(fit_wavenumber({g[0], g[1]}, T, guess, 4.5, 8.0), std::invalid_argument);
}

TEST(WaveReflection, RefusesGaugesHalfAWavelengthApartAndShortWindows) {
    const double T = 0.64, k = 12.1;
    const WaveRecord a = synthetic(0.25, 0.02, 0, 0, 0, T, k), b = synthetic(0.25 + M_PI / k, 0.02, 0, 0, 0, T, k);
    EXPECT_THROW(separate_incident_reflected({a, b}, T, k, 4.5, 8.0), std::invalid_argument);
    const WaveRecord c = synthetic(0.41, 0.02, 0, 0, 0, T, k);
    EXPECT_THROW(separate_incident_reflected({a, c}, T, k, 4.5, 4.55), std::invalid_argument);
}

TEST(WaveReflection, MeanWaveHeightIsCrestToTrough) {
    // Stokes-like: first harmonic 0.02, bound second harmonic 0.0036 in phase with the crest:
    // crest 0.0236, trough -0.0164 -> H = 0.04.
    WaveRecord g;
    const double w = 2 * M_PI / 0.64;
    for (int i = 0; i <= 1600; ++i) {
        const double t = 0.005 * i;
        g.t.push_back(t);
        g.eta.push_back(0.1 + 0.02 * std::cos(w * t) + 0.0036 * std::cos(2 * w * t));
    }
    // 5 ms sampling misses a crest by at most a1 (1 - cos(w dt / 2)) ~ 6e-6 m.
    EXPECT_NEAR(mean_wave_height(g, 1.0, 8.0), 0.04, 2e-5);
    EXPECT_EQ(mean_wave_height(g, 1.0, 1.1), 0.0);
}
