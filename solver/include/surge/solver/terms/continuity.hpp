// Continuity equation in the form DualSPHysics uses:
//   dρ_a/dt = Σ_b m_b (ρ_a/ρ_b) v_ab·∇_a W_ab
// (Monaghan 1992; for boundary particles under DBC, boundaries/dbc.hpp).
#pragma once

#include "surge/solver/terms/term.hpp"

namespace surge::solver {

struct Continuity : Term {
    static constexpr bool adds_drho = true;
    template <class Nb, int D, class P, class S>
    static void pair(const P&, const Pair<D>& q, PairRates<D>& r, S&, int) {
        r.drho += q.mb * q.rhoa * q.inv_rhob * q.fac * q.vr;
    }
};

}  // namespace surge::solver
