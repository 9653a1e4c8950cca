// The low-dissipation Riemann scheme after Zhang, Hu & Adams (2017, J. Comput. Phys. 335),
// RiemannSolver 1 and 2 (docs/solver.md): the central pressure gradient of the WCSPH
// scheme with the dissipative part of the pair's Riemann solution
// (terms/riemann_pressure.hpp) in place of the artificial viscosity, a physical viscosity
// (ViscoTreatment 2 or 3) beside it, continuity with a density dissipation (`Diffusion`:
// a DensityDT model with RiemannSolver 1, the Riemann one of terms/riemann_density.hpp
// with RiemannSolver 2), and `Extra` terms (particle shifting), all in one fused loop.
#pragma once

#include "surge/solver/schemes/pair_scheme.hpp"
#include "surge/solver/terms/continuity.hpp"
#include "surge/solver/terms/pressure_gradient.hpp"
#include "surge/solver/terms/riemann_pressure.hpp"

namespace surge::solver {

template <class Viscosity, class Diffusion, class... Extra>
using RiemannScheme =
    PairScheme<TermList<PressureGradient, RiemannPressureDissipation, Viscosity, Continuity,
                        Diffusion, Extra...>,
               TermList<PressureGradient, RiemannPressureDissipation, Viscosity>>;

}  // namespace surge::solver
