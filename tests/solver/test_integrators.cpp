// Symplectic step second order on a harmonic oscillator (issue 3, acceptance 3).
#include "surge/solver/sph/integrators.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace surge::solver;

namespace {

// x'' = −ω² x from x = 1, v = 0 to t = T with the solver's predictor/corrector, and
// dρ/dt = −k ρ alongside; returns the errors against cos(ωt) and exp(−kt).
struct Errors {
    double x, rho;
};
Errors run_oscillator(int steps) {
    const double omega = 2.0, k = 1.5, t_end = 3.0, dt = t_end / steps;
    VecN<1, double> r{{1.0}};
    VecN<1, float> v{{0.f}};
    float rho = 1000.f;
    for (int s = 0; s < steps; ++s) {
        const VecN<1, double> r0 = r;
        const VecN<1, float> v0 = v;
        const float rho0 = rho;
        VecN<1, float> f{{float(-omega * omega * r[0])}};
        symplectic_predict<1>(r0, v0, rho0, f, float(-k * rho), dt, r, v, rho);
        VecN<1, float> fh{{float(-omega * omega * r[0])}};
        const float rho_half = rho;
        symplectic_correct<1>(r0, v0, rho0, rho_half, fh, float(-k * rho_half), dt, r, v, rho);
    }
    return {std::fabs(r[0] - std::cos(omega * t_end)),
            std::fabs(double(rho) - 1000.0 * std::exp(-k * t_end))};
}

}  // namespace

TEST(Symplectic, SecondOrderOnHarmonicOscillator) {
    // Halving dt divides a second-order global error by 4; first order would give 2.
    // Velocities are float, so keep dt large enough that rounding (1e-7 per step) stays
    // well below the truncation error (ω dt)² ~ 1e-3..1e-4.
    const Errors e1 = run_oscillator(100), e2 = run_oscillator(200), e3 = run_oscillator(400);
    const double p1 = std::log2(e1.x / e2.x), p2 = std::log2(e2.x / e3.x);
    EXPECT_NEAR(p1, 2.0, 0.2);
    EXPECT_NEAR(p2, 2.0, 0.2);
    const double q1 = std::log2(e1.rho / e2.rho);
    EXPECT_NEAR(q1, 2.0, 0.3);
    EXPECT_LT(e3.x, 1e-3);
}

TEST(Symplectic, DensityUpdateIsPadeOfExponential) {
    // ρ¹ = ρ (2 − ε)/(2 + ε) with ε = k dt equals ρ exp(−k dt) to O(ε³).
    const double eps = 0.01;
    const double r = symplectic_density(1000.f, 1000.f, float(-eps * 1000.0), 1.0);
    EXPECT_NEAR(r, 1000.0 * std::exp(-eps), 1000.0 * eps * eps * eps / 12 + 1e-4);
}

TEST(Verlet, EulerAndLeapfrogSteps) {
    VecN<1, double> r{{0.0}};
    VecN<1, float> v{{1.f}};
    float rho = 1000.f;
    const VecN<1, float> f{{2.f}};
    // Leapfrog: v¹ = v⁻¹ + 2 dt F; r¹ = r + dt v + dt²/2 F.
    verlet_step<1>(false, VecN<1, float>{{0.5f}}, 999.f, f, 4.f, 0.1, r, v, rho);
    EXPECT_DOUBLE_EQ(r[0], 0.1 + 0.5 * 0.01 * 2.0);
    EXPECT_FLOAT_EQ(v[0], 0.5f + 0.4f);
    EXPECT_FLOAT_EQ(rho, 999.f + 0.8f);
    // Euler: v¹ = v + dt F.
    verlet_step<1>(true, VecN<1, float>{{0.f}}, 0.f, f, 4.f, 0.1, r, v, rho);
    EXPECT_FLOAT_EQ(v[0], 0.9f + 0.2f);
}
