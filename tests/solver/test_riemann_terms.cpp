// The two halves of the Riemann scheme (terms/riemann_pressure.hpp, terms/riemann_density.hpp)
// on single pairs, against the linearised Riemann solution of Zhang, Hu & Adams (2017)
// written out here in double from the states of a and b along e_ab = (r_b − r_a)/|r_ab|:
//   U_L = v_a·e, U_R = v_b·e, β = min(3 max(U_L − U_R, 0), c0),
//   P* = (p_a + p_b)/2 + ρ0 β (U_L − U_R)/2,
//   v* = (v_a + v_b)/2 + (p_a − p_b)/(2 ρ̄ c0) e,  ρ̄ = (ρ_a + ρ_b)/2,
// momentum  dv_a/dt = −m_b 2P*/(ρ_a ρ_b) ∇_a W,   continuity  dρ_a/dt = 2ρ_a (m_b/ρ_b)(v_a − v*)·∇_a W.
// The central terms (pressure gradient, continuity) plus the Riemann ones must give these
// to float rounding (1e-5 relative): this checks the split of the paper's fluxes into
// terms, the sign of each, and the limiter on both of its branches.
#include "surge/solver/terms/continuity.hpp"
#include "surge/solver/terms/pressure_gradient.hpp"
#include "surge/solver/terms/riemann_density.hpp"
#include "surge/solver/terms/riemann_pressure.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace surge::solver;

namespace {

struct State {
    double x, z, vx, vz, rho, p;
};

constexpr double kC0 = 20, kRho0 = 1000, kMass = 0.01, kFac = -3.0e4;   // F = W'/r < 0

Physics<2> physics() {
    Physics<2> ph;
    ph.rho0 = float(kRho0);
    ph.c0 = float(kC0);
    return ph;
}

Pair<2> pair_of(const State& a, const State& b) {
    Pair<2> q{};
    q.dx[0] = float(a.x - b.x);
    q.dx[1] = float(a.z - b.z);
    q.dv[0] = float(a.vx - b.vx);
    q.dv[1] = float(a.vz - b.vz);
    q.r2 = q.dx[0] * q.dx[0] + q.dx[1] * q.dx[1];
    q.r = std::sqrt(q.r2);
    q.fac = float(kFac);
    q.vr = q.dv[0] * q.dx[0] + q.dv[1] * q.dx[1];
    q.rhoa = float(a.rho);
    q.pra = float(a.p);
    q.inv_rhoa = float(1 / a.rho);
    q.rhob = float(b.rho);
    q.prb = float(b.p);
    q.inv_rhob = float(1 / b.rho);
    q.inv_rho_sum = float(1 / (a.rho + b.rho));
    q.mb = float(kMass);
    q.in = true;
    return q;
}

struct Reference {
    double acc[2], drho;
};

// The paper's fluxes for the pair, in double.
Reference riemann_reference(const State& a, const State& b) {
    const double dx = a.x - b.x, dz = a.z - b.z, r = std::hypot(dx, dz);
    const double ex = -dx / r, ez = -dz / r;   // e_ab, from a to b
    const double ul = a.vx * ex + a.vz * ez, ur = b.vx * ex + b.vz * ez;
    const double beta = std::min(3 * std::max(ul - ur, 0.0), kC0);
    const double pstar = 0.5 * (a.p + b.p) + 0.5 * kRho0 * beta * (ul - ur);
    const double ud = (a.p - b.p) / (2 * 0.5 * (a.rho + b.rho) * kC0);
    const double vsx = 0.5 * (a.vx + b.vx) + ud * ex, vsz = 0.5 * (a.vz + b.vz) + ud * ez;
    const double gx = kFac * dx, gz = kFac * dz;   // ∇_a W
    Reference out;
    out.acc[0] = -kMass * 2 * pstar / (a.rho * b.rho) * gx;
    out.acc[1] = -kMass * 2 * pstar / (a.rho * b.rho) * gz;
    out.drho = 2 * a.rho * kMass / b.rho * ((a.vx - vsx) * gx + (a.vz - vsz) * gz);
    return out;
}

// Adds term T's contribution for the pair (a fluid neighbour) to r.
template <class T>
void add(const Physics<2>& ph, const Pair<2>& q, PairRates<2>& r) {
    int sums = 0;
    T::template pair<FluidNeighbours>(T::Params::make(ph), q, r, sums, 0);
}

// What the fused loop makes of the four terms: acc = −m_b grad ∇_a W, drho summed.
Reference terms_of(const State& a, const State& b) {
    const Physics<2> ph = physics();
    const Pair<2> q = pair_of(a, b);
    PairRates<2> r;
    add<PressureGradient>(ph, q, r);
    add<RiemannPressureDissipation>(ph, q, r);
    add<Continuity>(ph, q, r);
    add<RiemannDensityDissipation>(ph, q, r);
    Reference out;
    for (int k = 0; k < 2; ++k) out.acc[k] = -double(q.mb) * r.grad * q.fac * q.dx[k];
    out.drho = r.drho;
    return out;
}

void expect_close(double got, double want, const char* what) {
    EXPECT_NEAR(got, want, 1e-5 * std::max(1.0, std::fabs(want))) << what;
}

void expect_matches_paper(const State& a, const State& b) {
    const Reference want = riemann_reference(a, b), got = terms_of(a, b);
    expect_close(got.acc[0], want.acc[0], "acc x");
    expect_close(got.acc[1], want.acc[1], "acc z");
    expect_close(got.drho, want.drho, "drho");
}

}  // namespace

TEST(RiemannTerms, ApproachingPairMatchesTheLinearisedRiemannSolution) {
    // a moves towards b at 0.3 m/s relative, slowly: the limiter's linear branch (3 ΔU < c0).
    expect_matches_paper({0, 0, 0.2, -0.1, 1002, 400}, {0.003, 0.001, -0.1, 0.0, 999, -100});
}

TEST(RiemannTerms, ImpactSaturatesTheLimiterAtTheAcousticDissipation) {
    // ΔU = 12 m/s > c0/3: β = c0, P* = p̄ + ρ0 c0 ΔU/2.
    expect_matches_paper({0, 0, 6, 0, 1010, 2000}, {0.003, 0, -6, 0, 1000, 0});
    const State a{0, 0, 6, 0, 1000, 0}, b{0.003, 0, -6, 0, 1000, 0};
    const Pair<2> q = pair_of(a, b);
    PairRates<2> r;
    add<RiemannPressureDissipation>(physics(), q, r);
    EXPECT_NEAR(r.grad, kRho0 * kC0 * 12 / (1000.0 * 1000.0), 1e-6);
}

TEST(RiemannTerms, SeparatingPairHasNoMomentumDissipation) {
    const State a{0, 0, -0.2, 0, 1000, 300}, b{0.003, 0, 0.2, 0, 1000, 300};
    const Pair<2> q = pair_of(a, b);
    PairRates<2> r;
    add<RiemannPressureDissipation>(physics(), q, r);
    EXPECT_EQ(r.grad, 0.f);
    expect_matches_paper(a, b);
}

TEST(RiemannTerms, DensityDissipationTakesDensityFromTheHigherPressure) {
    // At rest, a at the higher pressure: only the density term acts, a loses density and
    // b gains the same (equal masses and densities), so Σ m/ρ² dρ vanishes to first order.
    const State a{0, 0, 0, 0, 1000, 500}, b{0.003, 0.002, 0, 0, 1000, 100};
    const Physics<2> ph = physics();
    PairRates<2> ra, rb;
    add<RiemannDensityDissipation>(ph, pair_of(a, b), ra);
    add<RiemannDensityDissipation>(ph, pair_of(b, a), rb);
    EXPECT_LT(ra.drho, 0.f);
    EXPECT_NEAR(ra.drho, -rb.drho, 1e-6 * std::fabs(ra.drho));
    expect_matches_paper(a, b);
}

TEST(RiemannTerms, HydrostaticPressureIsNotDiffused) {
    // b 3 mm above a, both at rest, p_a − p_b = ρ0 |g| Δz exactly: Surge's density
    // dissipation acts on the departure from hydrostatic only (riemann_density.hpp), so it
    // is zero here, and a 200 Pa excess at a is diffused as if g were 0.
    Physics<2> ph = physics();
    ph.gravity[1] = -9.81f;
    const double dz = 0.003, dph = kRho0 * 9.81 * dz;
    const State a{0, 0, 0, 0, 1000, 500 + dph}, b{0, dz, 0, 0, 1000, 500};
    PairRates<2> r;
    add<RiemannDensityDissipation>(ph, pair_of(a, b), r);
    EXPECT_NEAR(r.drho, 0.f, 1e-6);
    const State a2{0, 0, 0, 0, 1000, 700 + dph};
    PairRates<2> r2, r0;
    add<RiemannDensityDissipation>(ph, pair_of(a2, b), r2);
    const State a0{0, 0, 0, 0, 1000, 700};
    add<RiemannDensityDissipation>(physics(), pair_of(a0, b), r0);
    EXPECT_LT(r2.drho, 0.f);
    EXPECT_NEAR(r2.drho, r0.drho, 1e-4 * std::fabs(r0.drho));
}
