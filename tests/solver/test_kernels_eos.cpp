// Kernel normalisation and gradient on a lattice; Tait EOS round trip (issue 3, acceptance 3).
#include "surge/solver/sph/eos.hpp"
#include "surge/solver/sph/kernels.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace surge::solver;

namespace {

// Sums over a square/cubic lattice of spacing dp around a point offset from a site:
// S0 = Σ V W (partition of unity), S1 = Σ V ∇W (should vanish by symmetry) and
// G_ij = Σ V (x_b − x_a)_i (∇_a W)_j ... with ∇_a W_ab = F r_ab, r_ab = x_a − x_b, a linear
// field f = c·x gives Σ V (f_b − f_a) ∇_a W = −(c·r_ab) F r_ab summed = c (i.e. the SPH
// gradient estimate Σ V (f_b − f_a) ∇_a W_ab equals ∇f when Σ V r⊗r F = −I).
template <int D, class K>
void lattice_sums(const K& k, double dp, const double* offset, double& s0, double* s1,
                  double g[3][3]) {
    s0 = 0;
    for (int i = 0; i < 3; ++i) {
        s1[i] = 0;
        for (int j = 0; j < 3; ++j) g[i][j] = 0;
    }
    const double vol = std::pow(dp, D);
    const int n = int(std::ceil(2 * k.h / dp)) + 2;
    const int nz = D == 3 ? n : 0;
    for (int a = -n; a <= n; ++a)
        for (int b = -n; b <= n; ++b)
            for (int c = -nz; c <= nz; ++c) {
                const double r[3] = {offset[0] - a * dp, offset[1] - b * dp,
                                     D == 3 ? offset[2] - c * dp : 0.0};   // r_ab = x_a − x_b
                const double rr = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
                if (rr >= 2 * k.h) continue;
                s0 += vol * k.w(float(rr));
                const double f = rr > 0 ? k.fac(float(rr)) : 0;
                for (int i = 0; i < D; ++i) {
                    s1[i] += vol * f * r[i];
                    for (int j = 0; j < D; ++j) g[i][j] += vol * (-r[i]) * f * r[j];
                }
            }
}

template <int D, class K>
void check_kernel(double coefh) {
    const double dp = 0.01, h = coefh * std::sqrt(D * dp * dp);
    K k(h);
    const double offsets[2][3] = {{0, 0, 0}, {0.3 * dp, 0.17 * dp, 0.41 * dp}};
    for (const auto& off : offsets) {
        double s0, s1[3], g[3][3];
        lattice_sums<D>(k, dp, off, s0, s1, g);
        // Midpoint quadrature of a smooth kernel over many (>~ 30) lattice points: the
        // errors are far below 1 % for h/dp >= 1.2 sqrt(D); 1 % catches a wrong alpha
        // (which would be off by tens of percent).
        EXPECT_NEAR(s0, 1.0, 0.01) << "D=" << D;
        for (int i = 0; i < D; ++i) {
            // Σ V ∇W vanishes exactly on a site by symmetry; off a site the lattice sum has
            // an aliasing error of order the kernel's Fourier transform at 2π/dp, ~1 % of
            // 1/h for Wendland at h/dp = 1.7 (measured 1.4 %); 3 % of 1/h still fails a
            // kernel whose gradient is not odd or whose scale is wrong.
            EXPECT_NEAR(s1[i] * h, 0.0, 0.03);
            // -Σ V r_i F r_j = δ_ij: the gradient of a linear field is reproduced.
            for (int j = 0; j < D; ++j) EXPECT_NEAR(g[i][j], i == j ? 1.0 : 0.0, 0.01);
        }
    }
}

}  // namespace

TEST(Kernel, WendlandNormalisedAndGradientOnLattice2D) { check_kernel<2, WendlandKernel<2>>(1.2); }
TEST(Kernel, WendlandNormalisedAndGradientOnLattice3D) { check_kernel<3, WendlandKernel<3>>(1.2); }
TEST(Kernel, CubicSplineNormalisedAndGradientOnLattice2D) {
    check_kernel<2, CubicSplineKernel<2>>(1.2);
}
TEST(Kernel, CubicSplineNormalisedAndGradientOnLattice3D) {
    check_kernel<3, CubicSplineKernel<3>>(1.2);
}

TEST(Kernel, FactorIsDerivativeOverR) {
    // F(r) = (dW/dr)/r checked against a central difference of W.
    WendlandKernel<2> w(0.02);
    CubicSplineKernel<3> c(0.02);
    for (double r : {0.003, 0.011, 0.019, 0.025, 0.033}) {
        const double e = 1e-5;
        const double dw = (double(w.w(float(r + e))) - w.w(float(r - e))) / (2 * e);
        EXPECT_NEAR(w.fac(float(r)) * r, dw, 1e-3 * std::fabs(dw) + 2.0);
        const double dc = (double(c.w(float(r + e))) - c.w(float(r - e))) / (2 * e);
        EXPECT_NEAR(c.fac(float(r)) * r, dc, 1e-3 * std::fabs(dc) + 20.0);
    }
    EXPECT_EQ(w.w(0.04f), 0.f);
    EXPECT_EQ(w.fac(0.0401f), 0.f);
}

TEST(Eos, TaitRoundTrip) {
    const double c0 = 44.3, rho0 = 1000, gamma = 7, b = c0 * c0 * rho0 / gamma;
    TaitEos eos(rho0, b, gamma);
    TaitEos eos_generic(rho0, b, 7.0000001);  // through pow()
    for (double rho : {950.0, 990.0, 1000.0, 1003.5, 1010.0, 1050.0}) {
        const double p = eos.pressure(float(rho));
        // Exact formula in double; float evaluation is good to a few ulps of B(rho/rho0)^7.
        const double pe = b * (std::pow(rho / rho0, 7) - 1);
        EXPECT_NEAR(p, pe, 1e-6 * b * std::pow(rho / rho0, 7) + 1e-3);
        EXPECT_NEAR(eos.density(p), rho, 1e-4);
        EXPECT_NEAR(eos_generic.pressure(float(rho)), pe, 1e-5 * b);
    }
    // Small compressions: p ≈ c0² (ρ − ρ0), the speed of sound is c0.
    const double drho = 0.1;
    EXPECT_NEAR(eos.pressure(float(rho0 + drho)) / drho, c0 * c0, 0.01 * c0 * c0);
}
