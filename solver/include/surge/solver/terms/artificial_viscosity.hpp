// Artificial viscosity of Monaghan (1992), DualSPHysics ViscoTreatment 1:
//   dv_a/dt −= Σ_b m_b Π_ab ∇_a W_ab,
//   Π_ab = −α c0 μ_ab / ρ̄_ab  when v_ab·r_ab < 0 (approaching), else 0,
//   μ_ab = h v_ab·r_ab/(|r_ab|² + η²),  ρ̄_ab = (ρ_a + ρ_b)/2,
// α = Visco, times ViscoBoundFactor when b is a boundary particle.
#pragma once

#include "surge/solver/terms/term.hpp"

namespace surge::solver {

struct ArtificialViscosity : Term {
    static constexpr bool adds_grad = true;
    static constexpr int treatment = 1;   // ViscoTreatment
    struct Params {
        // Π_ab = coef μ'_ab/(ρ_a + ρ_b) with μ' = μ/h, coef = −2 α c0 h, per group of b.
        float coef_fluid = 0, coef_bound = 0;
        template <int D>
        static Params make(const Physics<D>& ph) {
            return {coef(ph.visco, ph), coef(ph.visco * ph.visco_bound_factor, ph)};
        }
        // As a wall particle feels its fluid neighbours (floating bodies: the force on the
        // body is minus the one its particles exert on the fluid).
        Params wall_side() const { return {coef_bound, coef_bound}; }
        template <int D>
        static float coef(float alpha, const Physics<D>& ph) { return -alpha * ph.c0 * ph.h * 2.f; }
    };
    template <class Nb, int D, class S>
    static void pair(const Params& p, const Pair<D>& q, PairRates<D>& r, S&, int) {
        const float coef = Nb::fluid ? p.coef_fluid : p.coef_bound;
        const float pi = coef * q.vr_r2 * q.inv_rho_sum;
        r.grad += q.vr < 0 ? pi : 0.f;
    }
};

}  // namespace surge::solver
