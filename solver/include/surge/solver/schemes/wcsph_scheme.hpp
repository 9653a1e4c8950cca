// The weakly compressible SPH scheme of DualSPHysics (docs/design.md §3): momentum from
// the pressure gradient and a viscosity model, density from continuity and a
// density-diffusion model, gravity added once per particle; `Extra` terms (particle
// shifting) join the same fused loop.
#pragma once

#include "surge/solver/schemes/pair_scheme.hpp"
#include "surge/solver/terms/continuity.hpp"
#include "surge/solver/terms/pressure_gradient.hpp"

namespace surge::solver {

template <class Viscosity, class Diffusion, class... Extra>
using WcsphScheme =
    PairScheme<TermList<PressureGradient, Viscosity, Continuity, Diffusion, Extra...>,
               TermList<PressureGradient, Viscosity>>;

}  // namespace surge::solver
