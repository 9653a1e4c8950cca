// Density diffusion (DualSPHysics DensityDT), the part all its variants share:
//   D_a = 2δ h c0 Σ_b ψ_ab (r_ab·∇_a W_ab)/(|r_ab|² + η²) · m_b/ρ_b   over fluid b,
// δ = DensityDTvalue, added to dρ_a/dt. The variants differ in ψ_ab (the Psi policy,
// density_diffusion_molteni.hpp and density_diffusion_fourtakas.hpp) and in where the
// term applies: DensityDT 1 and 2 only to fluid particles with no boundary particle
// within 2h, DensityDT 3 ("full") to every fluid particle.
#pragma once

#include "surge/solver/terms/term.hpp"

namespace surge::solver {

template <class Psi>
struct DensityDiffusion : Term {
    struct Params {
        float coef = 0;           // 2 δ h c0
        bool everywhere = false;  // DensityDT 3
        typename Psi::Params psi;
        template <int D>
        static Params make(const Physics<D>& ph) {
            return {ph.ddt_coef, ph.ddt == 3, Psi::Params::make(ph)};
        }
    };
    template <int D>
    struct Sums {
        float sum[kLanes];
        int bound_pairs[kLanes];   // boundary neighbours within 2h
        Sums() {
            for (int j = 0; j < kLanes; ++j) {
                sum[j] = 0;
                bound_pairs[j] = 0;
            }
        }
    };
    template <class Nb, int D>
    static void pair(const Params& p, const Pair<D>& q, PairRates<D>&, Sums<D>& s, int j) {
        if constexpr (Nb::fluid) {
            float psi = q.rhoa - q.rhob;
            Psi::add_hydrostatic(p.psi, q, psi);
            const float dd = psi * q.fac * q.r2 * q.inv_r2eta * (q.mb * q.inv_rhob);
            s.sum[j] += q.in ? dd : 0.f;
        } else {
            s.bound_pairs[j] += q.in ? 1 : 0;
        }
    }
    template <int D>
    static void finish(const Params& p, const Sums<D>& s, FluidRates<D>& r) {
        if (p.everywhere || lane_sum(s.bound_pairs) == 0) r.drho += p.coef * lane_sum(s.sum);
    }
};

}  // namespace surge::solver
