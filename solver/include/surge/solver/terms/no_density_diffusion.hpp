// No density diffusion (DualSPHysics DensityDT 0): continuity alone.
#pragma once

#include "surge/solver/terms/term.hpp"

namespace surge::solver {

struct NoDensityDiffusion : Term {
    template <int D>
    static bool selected(const Physics<D>& ph) { return ph.ddt == 0; }
};

}  // namespace surge::solver
