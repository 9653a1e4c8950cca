// Dynamic boundary conditions (DBC, Boundary 1; Dalrymple & Knio 2001, Crespo et al. 2007):
// a boundary particle is a fluid-like particle whose density follows continuity from its
// fluid neighbours, so that its pressure (from the equation of state) repels the fluid.
// The integrators keep it at or above rho0 (wcsph_step.cpp), so walls never attract.
#pragma once

#include "surge/solver/sph/neighbour_grid.hpp"
#include "surge/solver/sph/particle_view.hpp"
#include "surge/solver/sph/physics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace surge::solver {

// DBC (Dalrymple & Knio 2001; Crespo et al. 2007): a boundary particle's density follows
// continuity from its fluid neighbours, dρ_a/dt = Σ_b m_b (ρ_a/ρ_b) v_ab·∇_a W_ab.
template <int D, class Kernel>
inline float boundary_continuity(const Kernel& kern, const Physics<D>& ph,
                                 const NeighbourGrid<D>& grid, const ParticleView<D>& pv,
                                 std::uint32_t a, PairStats& st) {
    int c[D];
    grid.coords_of_cell(pv.cell[a], c);
    const VecN<D, double> pa = pv.pos[a];
    const VecN<D, float> va = pv.vel[a];
    const float rhoa = pv.rho[a];
    float ar = 0, visc_dt = st.visc_dt;
    std::uint64_t pairs = 0;
    grid.for_each_range(c, 1, [&](std::uint32_t first, std::uint32_t last) {
        for (std::uint32_t b = first; b < last; ++b) {
            VecN<D, float> dx;
            for (int k = 0; k < D; ++k) dx[k] = float(pa[k] - pv.pos[b][k]);
            const float r2 = norm2(dx);
            if (r2 >= ph.support2 || r2 < 1e-18f) continue;
            ++pairs;
            const float fac = kern.fac(std::sqrt(r2));
            VecN<D, float> dv;
            for (int k = 0; k < D; ++k) dv[k] = va[k] - pv.vel[b][k];
            const float vr = dot(dv, dx);
            visc_dt = std::max(visc_dt, std::fabs(vr / (r2 + ph.eta2)));
            ar += ph.mass_fluid * (rhoa / pv.rho[b]) * fac * vr;
        }
    });
    st.visc_dt = visc_dt;
    st.pairs += pairs;
    return ar;
}

}  // namespace surge::solver
