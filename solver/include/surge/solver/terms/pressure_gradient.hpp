// Pressure gradient, the symmetric form of Monaghan (1992):
//   dv_a/dt = −Σ_b m_b (p_a + p_b)/(ρ_a ρ_b) ∇_a W_ab
// It conserves linear momentum exactly: the pair's force on a is minus the one on b.
#pragma once

#include "surge/solver/terms/term.hpp"

namespace surge::solver {

struct PressureGradient : Term {
    static constexpr bool adds_grad = true;
    template <class Nb, int D, class P, class S>
    static void pair(const P&, const Pair<D>& q, PairRates<D>& r, S&, int) {
        r.grad += (q.pra + q.prb) * q.inv_rhob * q.inv_rhoa;
    }
};

}  // namespace surge::solver
