// The hooks a term of the pair loop may define (docs/design.md §4). A term derives from
// Term and hides the hooks it needs; the others stay empty and vanish when inlined.
//
//   adds_grad, adds_acc, adds_drho    whether pair() writes PairRates::grad / acc / drho
//   struct Params;                    constants of the term, made once from Physics
//   template <int D> struct Sums;     lane sums of its own (e.g. a diffusion sum)
//   pair<Nb>(params, pair, rates, sums, lane)
//                                     one pair with a neighbour of group Nb
//   finish(params, sums, rates)       turns its sums into particle a's rates
//   bind(params, view)                points its params at per-particle fields of its own
//                                     (ParticleView), once per interaction
//   keep<D>(params, sums, a, rho_a)   after fluid particle a's pairs: stores what the term
//                                     keeps per particle (e.g. the SPS stress)
//
// Adding a term is a new file with such a struct, plus its place in a scheme
// (schemes/registry.hpp).
#pragma once

#include "surge/solver/sph/particle_view.hpp"
#include "surge/solver/sph/physics.hpp"
#include "surge/solver/terms/pair.hpp"

namespace surge::solver {

struct Term {
    static constexpr bool adds_grad = false;   // pair() adds to PairRates::grad
    static constexpr bool adds_acc = false;    // pair() adds to PairRates::acc
    static constexpr bool adds_drho = false;   // pair() adds to PairRates::drho
    struct Params {
        template <int D>
        static Params make(const Physics<D>&) { return {}; }
        Params wall_side() const { return *this; }   // as a wall particle feels the fluid
    };
    template <int D>
    struct Sums {};
    template <class Nb, int D, class P, class S>
    static void pair(const P&, const Pair<D>&, PairRates<D>&, S&, int) {}
    template <int D, class P, class S>
    static void finish(const P&, const S&, FluidRates<D>&) {}
    template <class P, int D>
    static void bind(P&, const ParticleView<D>&) {}
    template <int D, class P, class S>
    static void keep(const P&, const S&, std::uint32_t, float) {}
};

}  // namespace surge::solver
