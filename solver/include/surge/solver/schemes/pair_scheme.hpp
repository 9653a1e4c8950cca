// A scheme of the pair loop: the terms a fluid particle sums over its neighbours
// (FluidTerms, one fused pass, schemes/pair_loop.hpp) and the ones that make the fluid's
// force on a wall particle (WallForceTerms, bodies/floating_force.hpp), with their
// parameters. The schemes a case can choose are assembled from it in wcsph_scheme.hpp and
// riemann_scheme.hpp and selected in registry.hpp.
#pragma once

#include "surge/solver/schemes/term_list.hpp"

namespace surge::solver {

template <class Fluid, class WallForce>
struct PairScheme;

template <class... Fluid, class... WallForce>
struct PairScheme<TermList<Fluid...>, TermList<WallForce...>> {
    using FluidTerms = TermList<Fluid...>;
    using WallForceTerms = TermList<WallForce...>;

    template <int D>
    static typename FluidTerms::Params fluid_params(const Physics<D>& ph) {
        return FluidTerms::make(ph);
    }
    // Each term as a wall particle feels its fluid neighbours (e.g. the viscosity times
    // ViscoBoundFactor).
    template <int D>
    static typename WallForceTerms::Params wall_force_params(const Physics<D>& ph) {
        return {WallForce::Params::make(ph).wall_side()...};
    }
    // The same, bound to the per-particle fields of terms that keep state (ParticleView):
    // what the solver uses.
    template <int D>
    static typename FluidTerms::Params fluid_params(const Physics<D>& ph, const ParticleView<D>& pv) {
        typename FluidTerms::Params p = fluid_params(ph);
        FluidTerms::bind(p, pv);
        return p;
    }
    template <int D>
    static typename WallForceTerms::Params wall_force_params(const Physics<D>& ph,
                                                             const ParticleView<D>& pv) {
        typename WallForceTerms::Params p = wall_force_params(ph);
        WallForceTerms::bind(p, pv);
        return p;
    }
};

}  // namespace surge::solver
