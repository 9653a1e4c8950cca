// The models a case can choose, and the schemes they make (docs/design.md §4). A new
// viscosity or density-diffusion model is one file in terms/ plus its line here.
//
//   ViscoTreatment 1  ArtificialViscosity (Monaghan 1992)
//                  2  LaminarSpsViscosity (Lo & Shao 2002 + Dalrymple & Rogers 2006)
//                  3  LaminarViscosity (Lo & Shao 2002)
//   DensityDT      0  none, 1 Molteni & Colagrossi 2009, 2 and 3 Fourtakas et al. 2019
//   Shifting       0  none, 1–3 ParticleShifting (Lind et al. 2012; the mode picks the walls
//                     that cancel it at run time)
//   RiemannSolver  0  the WCSPH scheme above (DualSPHysics)
//                  1  RiemannScheme (after Zhang, Hu & Adams 2017): the Riemann momentum
//                     dissipation in place of the artificial viscosity, with ViscoTreatment
//                     2 or 3 and any DensityDT
//                  2  the same with the Riemann density dissipation (RiemannDensityDissipation)
//                     in place of DensityDT (which must be 0)
//   Kernel         1  cubic spline, 2 Wendland C2
#pragma once

#include "surge/solver/schemes/riemann_scheme.hpp"
#include "surge/solver/schemes/type_list.hpp"
#include "surge/solver/schemes/wcsph_scheme.hpp"
#include "surge/solver/sph/kernels.hpp"
#include "surge/solver/terms/artificial_viscosity.hpp"
#include "surge/solver/terms/density_diffusion_fourtakas.hpp"
#include "surge/solver/terms/density_diffusion_molteni.hpp"
#include "surge/solver/terms/laminar_sps_viscosity.hpp"
#include "surge/solver/terms/laminar_viscosity.hpp"
#include "surge/solver/terms/no_density_diffusion.hpp"
#include "surge/solver/terms/riemann_density.hpp"
#include "surge/solver/terms/shifting.hpp"

#include <stdexcept>
#include <type_traits>

namespace surge::solver {

using ViscosityModels = TypeList<ArtificialViscosity, LaminarViscosity, LaminarSpsViscosity>;
using DiffusionModels =
    TypeList<NoDensityDiffusion, MolteniColagrossi, Fourtakas<true>, Fourtakas<false>>;

// Selects a viscosity model by its ViscoTreatment number.
template <class V>
struct ByTreatment : V {
    using Model = V;
    template <int D>
    static bool selected(const Physics<D>& ph) { return V::treatment == int(ph.viscosity); }
};

template <int D, class Fn, class... Vs>
void select_viscosity(TypeList<Vs...>, const Physics<D>& ph, Fn&& fn) {
    select_first(TypeList<ByTreatment<Vs>...>{}, "viscosity",
                 [&](auto v) { fn(typename decltype(v)::Model{}); }, ph);
}

// Calls fn(Scheme{}) with the scheme the case's parameters choose.
template <int D, class Fn>
void with_scheme(const Physics<D>& ph, Fn&& fn) {
    select_viscosity(ViscosityModels{}, ph, [&](auto visc) {
        using Visc = decltype(visc);
        if (ph.riemann) {
            // The Riemann dissipation replaces the artificial viscosity (the case check
            // refuses ViscoTreatment 1 with it), so that pairing is never instantiated.
            if constexpr (!std::is_same_v<Visc, ArtificialViscosity>) {
                auto with_diffusion = [&](auto diff) {
                    using Diff = decltype(diff);
                    if (ph.shifting == 0) fn(RiemannScheme<Visc, Diff>{});
                    else fn(RiemannScheme<Visc, Diff, ParticleShifting>{});
                };
                if (ph.riemann == 2) with_diffusion(RiemannDensityDissipation{});
                else select_first(DiffusionModels{}, "density diffusion", with_diffusion, ph);
            } else {
                throw std::invalid_argument("RiemannSolver 1 needs ViscoTreatment 2 or 3");
            }
            return;
        }
        select_first(DiffusionModels{}, "density diffusion", [&](auto diff) {
            using Diff = decltype(diff);
            if (ph.shifting == 0) fn(WcsphScheme<Visc, Diff>{});
            else fn(WcsphScheme<Visc, Diff, ParticleShifting>{});
        }, ph);
    });
}

// Calls fn(kernel) with the case's kernel (Kernel 1 or 2).
template <int D, class Fn>
void with_kernel(int kernel, double h, Fn&& fn) {
    if (kernel == 2) fn(WendlandKernel<D>(h));
    else fn(CubicSplineKernel<D>(h));
}

}  // namespace surge::solver
