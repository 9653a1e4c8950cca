// Density diffusion of Molteni & Colagrossi (2009), DualSPHysics DensityDT 1:
//   ψ_ab = ρ_a − ρ_b
// (see density_diffusion.hpp for the sum and where it applies).
#pragma once

#include "surge/solver/terms/density_diffusion.hpp"

namespace surge::solver {

struct MolteniPsi {
    struct Params {
        template <int D>
        static Params make(const Physics<D>&) { return {}; }
    };
    template <int D>
    static void add_hydrostatic(const Params&, const Pair<D>&, float&) {}
};

struct MolteniColagrossi : DensityDiffusion<MolteniPsi> {
    template <int D>
    static bool selected(const Physics<D>& ph) { return ph.ddt == 1; }
};

}  // namespace surge::solver
