// Laminar viscosity of Lo & Shao (2002), DualSPHysics ViscoTreatment 3 (and the laminar
// part of 2):
//   dv_a/dt += Σ_b m_b 4ν (r_ab·∇_a W_ab) / ((ρ_a + ρ_b)(|r_ab|² + η²)) v_ab,
// ν = Visco (kinematic, m²/s), times ViscoBoundFactor when b is a boundary particle.
// With ∇_a W_ab = F r_ab, r_ab·∇_a W_ab = F |r_ab|².
#pragma once

#include "surge/solver/terms/term.hpp"

namespace surge::solver {

struct LaminarViscosity : Term {
    static constexpr int treatment = 3;   // ViscoTreatment
    static constexpr bool adds_acc = true;
    struct Params {
        float nu_fluid = 0, nu_bound = 0;
        template <int D>
        static Params make(const Physics<D>& ph) {
            return {ph.visco, ph.visco * ph.visco_bound_factor};
        }
        Params wall_side() const { return {nu_bound, nu_bound}; }
    };
    template <class Nb, int D, class S>
    static void pair(const Params& p, const Pair<D>& q, PairRates<D>& r, S&, int) {
        const float lam_coef = q.mb * 4.f * (Nb::fluid ? p.nu_fluid : p.nu_bound);
        const float lam = lam_coef * q.fac * q.r2 * q.inv_rho_sum * q.inv_r2eta;
        for (int k = 0; k < D; ++k) r.acc[k] += lam * q.dv[k];
    }
};

}  // namespace surge::solver
