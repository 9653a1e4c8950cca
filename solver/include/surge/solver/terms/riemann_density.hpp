// Density dissipation of the Riemann solver of Zhang, Hu & Adams (2017, J. Comput. Phys.
// 335), Surge's RiemannSolver 1 (schemes/registry.hpp), in place of DensityDT.
//
// The continuity equation in Riemann form is dρ_a/dt = 2ρ_a Σ_b (m_b/ρ_b)(v_a − v*)·∇_a W_ab
// with the interface velocity of the linearised solver (e_ab = (r_b − r_a)/|r_ab|)
//   v* = (v_a + v_b)/2 + U_d e_ab,   U_d = (p_a − p_b)/(2 ρ̄ c0),   ρ̄ = (ρ_a + ρ_b)/2.
// Its central part is the usual continuity term (terms/continuity.hpp); the rest, with
// e_ab·∇_a W_ab = −|r_ab| W'(r_ab), is
//   dρ_a/dt += 2ρ_a Σ_b (m_b/ρ_b) W'(r_ab) |r_ab| (p_a − p_b)/((ρ_a + ρ_b) c0),
// a diffusion of pressure (W' < 0: the particle at the higher pressure loses density).
// Zhang et al. apply no limiter here. It is summed over fluid and boundary neighbours (an
// mDBC wall particle carries the pressure extrapolated from the fluid).
//
// Surge diffuses only the pressure's departure from hydrostatic, p_a − p_b − ρ0 g·r_ab,
// as Fourtakas et al. (2019) do for density diffusion (DensityDT 2, 3): the paper's form
// diffuses the hydrostatic gradient too, which cancels inside the fluid but not where the
// support is cut by the free surface. A surface particle then gains density from the
// water below it and the still-water level rose by 1.4 mm (2.8 % of the depth) in 0.8 s
// in the coarse flat flume before its wave arrived (docs/waves.md).
#pragma once

#include "surge/solver/terms/term.hpp"

namespace surge::solver {

struct RiemannDensityDissipation : Term {
    static constexpr bool adds_drho = true;
    struct Params {
        float two_over_c0 = 0;
        float rho0_g[3] = {};   // ρ0 g (the solver's axes, D components used)
        template <int D>
        static Params make(const Physics<D>& ph) {
            Params p;
            p.two_over_c0 = 2.f / ph.c0;
            for (int k = 0; k < D; ++k) p.rho0_g[k] = ph.rho0 * ph.gravity[k];
            return p;
        }
    };
    template <class Nb, int D, class S>
    static void pair(const Params& p, const Pair<D>& q, PairRates<D>& r, S&, int) {
        const float dw = q.fac * q.r;   // W'(|r_ab|)
        float dp = q.pra - q.prb;       // minus the hydrostatic difference ρ0 g·r_ab
        for (int k = 0; k < D; ++k) dp -= p.rho0_g[k] * q.dx[k];
        r.drho += p.two_over_c0 * q.rhoa * q.mb * q.inv_rhob * q.inv_rho_sum * dw * dp;
    }
};

}  // namespace surge::solver
