// Density diffusion of Fourtakas et al. (2019), DualSPHysics DensityDT 2 and 3:
//   ψ_ab = ρ_a − ρ_b + ρ0[(1 + ρ0 g z_ab/B)^(1/γ) − 1]
// The second part is the hydrostatic density difference between a and b, so the term
// diffuses only the dynamic part of the density (see density_diffusion.hpp for the sum).
// With x = ρ0 g z_ab/B small (|x| ≤ 1e-2 over the support, Physics::ddt_series),
// (1 + x)^(1/γ) − 1 is its 4-term Taylor series (remainder < 1e-8 of the first term, exact
// in float and branch-free, so the loop vectorises); otherwise powf.
#pragma once

#include "surge/solver/terms/density_diffusion.hpp"

#include <cmath>

namespace surge::solver {

template <bool Series>
struct FourtakasPsi {
    struct Params {
        float rho0 = 0, gz = 0, ga = 0;   // ρ0, ρ0 g/B, 1/γ
        float c2 = 0, c3 = 0, c4 = 0;     // series: a(a−1)/2, a(a−1)(a−2)/6, a(a−1)(a−2)(a−3)/24
        template <int D>
        static Params make(const Physics<D>& ph) {
            Params p;
            p.rho0 = ph.rho0;
            p.gz = ph.ddt_gz;
            p.ga = ph.inv_gamma;
            p.c2 = p.ga * (p.ga - 1) / 2;
            p.c3 = p.c2 * (p.ga - 2) / 3;
            p.c4 = p.c3 * (p.ga - 3) / 4;
            return p;
        }
    };
    template <int D>
    static void add_hydrostatic(const Params& p, const Pair<D>& q, float& psi) {
        const float x = p.gz * q.dx[D - 1];
        if constexpr (Series)
            psi += p.rho0 * (x * (p.ga + x * (p.c2 + x * (p.c3 + x * p.c4))));
        else
            psi += p.rho0 * (std::pow(1.f + x, p.ga) - 1.f);
    }
};

template <bool Series>
struct Fourtakas : DensityDiffusion<FourtakasPsi<Series>> {
    template <int D>
    static bool selected(const Physics<D>& ph) {
        return (ph.ddt == 2 || ph.ddt == 3) && ph.ddt_series == Series;
    }
};

}  // namespace surge::solver
