// Momentum dissipation of the low-dissipation Riemann solver of Zhang, Hu & Adams (2017,
// J. Comput. Phys. 335, "A weakly compressible SPH method based on a low-dissipation
// Riemann solver"), Surge's RiemannSolver 1 (schemes/registry.hpp).
//
// Along e_ab = (r_b − r_a)/|r_ab| the pair is a 1-D Riemann problem with left state a and
// right state b. The linearised (acoustic) solver gives the interface pressure
//   P* = (p_a + p_b)/2 + ρ0 β ΔU/2,   ΔU = (v_a − v_b)·e_ab = −v_ab·r_ab/|r_ab|,
// and the momentum equation uses 2P* where the central form uses p_a + p_b:
//   dv_a/dt = −Σ_b m_b 2P*/(ρ_a ρ_b) ∇_a W_ab.
// The central part is terms/pressure_gradient.hpp; this term adds the dissipative rest,
//   −Σ_b m_b ρ0 β ΔU/(ρ_a ρ_b) ∇_a W_ab.
// The low-dissipation limiter β = min(η max(ΔU, 0), c0), η = 3 (their eq. 19), makes it
// act only where a and b approach, and quadratically in ΔU: a smooth flow (a travelling
// wave, ΔU ≈ |∇v| |r_ab|) is hardly damped, an impact (ΔU → c0/η) gets the full acoustic
// dissipation ρ0 c0 ΔU. It takes the place of the artificial viscosity; a physical viscosity
// (ViscoTreatment 2 or 3) is added beside it. ρ0 c0 as the acoustic impedance of both sides,
// as SPHinXsys does for a weakly compressible fluid; the same against boundary particles.
#pragma once

#include "surge/solver/terms/term.hpp"

#include <algorithm>

namespace surge::solver {

struct RiemannPressureDissipation : Term {
    static constexpr bool adds_grad = true;
    static constexpr float kLimiter = 3;   // η of the limiter (Zhang, Hu & Adams 2017)
    struct Params {
        float rho0 = 0, c0 = 0;
        template <int D>
        static Params make(const Physics<D>& ph) { return {ph.rho0, ph.c0}; }
        Params wall_side() const { return *this; }   // the same on a wall particle's side
    };
    template <class Nb, int D, class S>
    static void pair(const Params& p, const Pair<D>& q, PairRates<D>& r, S&, int) {
        const float du = -q.vr / q.r;   // > 0 where a and b approach (masked lanes: any value)
        const float beta = std::min(kLimiter * std::max(du, 0.f), p.c0);
        r.grad += p.rho0 * beta * du * q.inv_rhoa * q.inv_rhob;
    }
};

}  // namespace surge::solver
