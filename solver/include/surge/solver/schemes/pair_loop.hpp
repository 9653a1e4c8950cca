// The fused pair loop: for particle a, every neighbour b of one group within 2h, with
// every term of a TermList applied to the pair in one pass (docs/design.md §4). The loop
// knows how neighbours are found and summed, not which physics it runs; the terms
// (terms/*.hpp) know the physics, not the loop.
//
// Neighbours come as contiguous index ranges (a row of cells, neighbour_grid.hpp), taken
// in blocks of kLanes: every lane is computed, the ones outside the support are masked,
// and GCC vectorises the block. Each lane keeps its own partial sums, reduced in a fixed
// order at the end, so the result depends only on the particle order, never on the
// threads. r_ab is formed in double (positions are double), the rest of the pair in float.
#pragma once

#include "surge/solver/schemes/term_list.hpp"
#include "surge/solver/sph/neighbour_grid.hpp"
#include "surge/solver/sph/particle_view.hpp"
#include "surge/solver/sph/particles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace surge::solver {

// The loop's own lane sums: acceleration, density rate, the viscous time-step bound and
// the pair count.
template <int D>
struct CoreSums {
    float acc[D][kLanes];
    float drho[kLanes], vdt[kLanes];
    int pairs[kLanes];
    CoreSums() {
        for (int j = 0; j < kLanes; ++j) {
            for (int k = 0; k < D; ++k) acc[k][j] = 0;
            drho[j] = vdt[j] = 0;
            pairs[j] = 0;
        }
    }
};

// Particle a as the loop sees it.
template <int D>
struct PairSelf {
    double pos[D];
    float vel[D];
    float rho, press;
    std::uint32_t index;   // a's place in the sorted arrays
};

template <int D>
inline PairSelf<D> pair_self(const ParticleView<D>& pv, std::uint32_t a) {
    PairSelf<D> s;
    for (int k = 0; k < D; ++k) {
        s.pos[k] = pv.x[k][a];
        s.vel[k] = pv.v[k][a];
    }
    s.rho = pv.rho[a];
    s.press = pv.press[a];
    s.index = a;
    return s;
}

static_assert(kLanes <= int(kPad), "a block may read up to kLanes - 1 past the last particle; the padding covers it");

// Pairs of a with the neighbours b in [first, last) of group Nb (mass mb), added to the
// lane sums L, S (locals of the caller, so that nothing aliases them).
template <int D, class Kernel, class Nb, class Terms>
[[gnu::always_inline]] inline void pair_rows(const Kernel& kl, const Physics<D>& ph, float mb,
                                             const typename Terms::Params& P,
                                             const ParticleView<D>& pv, const PairSelf<D>& a,
                                             std::uint32_t first, std::uint32_t last,
                                             CoreSums<D>& L, typename Terms::template Sums<D>& S) {
    const float s2 = ph.support2, eta2 = ph.eta2;
    // Named pointers per component (an array of pointers defeats the vectoriser).
    const double* __restrict X0 = pv.x[0];
    const double* __restrict X1 = pv.x[1];
    const double* __restrict X2 = pv.x[D - 1];
    const float* __restrict V0 = pv.v[0];
    const float* __restrict V1 = pv.v[1];
    const float* __restrict V2 = pv.v[D - 1];
    const double P0 = a.pos[0], P1 = a.pos[1], P2 = a.pos[D - 1];
    const float VA0 = a.vel[0], VA1 = a.vel[1], VA2 = a.vel[D - 1];
    const float rhoa = a.rho, pra = a.press, inv_rhoa = 1.f / a.rho;
    const float* __restrict RHO = pv.rho;
    const float* __restrict PR = pv.press;
    for (std::uint32_t base = first; base < last; base += kLanes) {
        const int nvalid = int(last - base);
        // Block-relative pointers give the vectoriser plain affine accesses.
        const double* __restrict x0 = X0 + base;
        const double* __restrict x1 = X1 + base;
        const double* __restrict x2 = X2 + base;
        const float* __restrict v0 = V0 + base;
        const float* __restrict v1 = V1 + base;
        const float* __restrict v2 = V2 + base;
        const float* __restrict rh = RHO + base;
        const float* __restrict pr = PR + base;
        for (int j = 0; j < kLanes; ++j) {
            Pair<D> q;
            q.dx[0] = float(P0 - x0[j]);
            q.dx[1] = float(P1 - x1[j]);
            if constexpr (D == 3) q.dx[2] = float(P2 - x2[j]);
            float r2 = q.dx[0] * q.dx[0];
            for (int k = 1; k < D; ++k) r2 += q.dx[k] * q.dx[k];
            q.r2 = r2;
            q.r = std::sqrt(r2);
            q.in = (j < nvalid) & (r2 < s2) & (r2 >= 1e-18f);
            q.fac = kl.fac_inside(q.r);
            q.dv[0] = VA0 - v0[j];
            q.dv[1] = VA1 - v1[j];
            if constexpr (D == 3) q.dv[2] = VA2 - v2[j];
            float vr = q.dv[0] * q.dx[0];
            for (int k = 1; k < D; ++k) vr += q.dv[k] * q.dx[k];
            q.vr = vr;
            q.inv_r2eta = 1.f / (r2 + eta2);
            q.vr_r2 = vr * q.inv_r2eta;
            q.rhoa = rhoa;
            q.pra = pra;
            q.inv_rhoa = inv_rhoa;
            q.rhob = rh[j];
            q.prb = pr[j];
            const float sum = rhoa + q.rhob;
            const float t = 1.f / (q.rhob * sum);
            q.inv_rhob = t * sum;
            q.inv_rho_sum = t * q.rhob;
            q.mb = mb;
            q.a = a.index;
            q.b = base + std::uint32_t(j);
            PairRates<D> r;
            Terms::template pair<Nb>(P, q, r, S, j);
            if constexpr (Terms::adds_grad) {
                const float mcf = q.in ? mb * r.grad * q.fac : 0.f;
                for (int k = 0; k < D; ++k) L.acc[k][j] -= mcf * q.dx[k];
            }
            if constexpr (Terms::adds_acc)
                for (int k = 0; k < D; ++k) L.acc[k][j] += q.in ? r.acc[k] : 0.f;
            if constexpr (Terms::adds_drho) L.drho[j] += q.in ? r.drho : 0.f;
            L.vdt[j] = std::max(L.vdt[j], q.in ? std::fabs(q.vr_r2) : 0.f);
            L.pairs[j] += q.in ? 1 : 0;
        }
    }
}

// Every pair of particle `self` with its neighbours of group Nb in the rows of `st`
// (neighbour_grid.hpp), added to the lane sums. A row searched from a periodic image of
// `self` sees `self` moved by the row's shift (zero without periodic axes).
template <int D, class Kernel, class Nb, class Terms>
inline void pairs_with_group(const Kernel& kern, const Physics<D>& ph, float mb,
                             const typename Terms::Params& params, const NeighbourGrid<D>& grid,
                             const typename NeighbourGrid<D>::Stencil& st,
                             const ParticleView<D>& pv, const PairSelf<D>& self,
                             CoreSums<D>& core, typename Terms::template Sums<D>& sums) {
    // Everything the loop reads is copied to locals (constants, the lane sums): nothing can
    // alias, so the compiler keeps it in registers and vectorises.
    const Kernel kl = kern;
    const typename Terms::Params P = params;
    CoreSums<D> L = core;
    typename Terms::template Sums<D> S = sums;
    const std::uint32_t* b = grid.cell_begin(Nb::group);
    if (!grid.any_periodic()) {
        for (int i = 0; i < st.rows; ++i) {
            const std::uint32_t first = b[st.c0[i]], last = b[st.c1[i] + 1];
            if (first < last) pair_rows<D, Kernel, Nb, Terms>(kl, ph, mb, P, pv, self, first, last, L, S);
        }
    } else {
        PairSelf<D> at = self;
        for (int i = 0; i < st.rows; ++i) {
            const std::uint32_t first = b[st.c0[i]], last = b[st.c1[i] + 1];
            if (first < last) {
                const double* shift = grid.image_shift(st.image[i]);
                for (int k = 0; k < D; ++k) at.pos[k] = self.pos[k] + shift[k];
                pair_rows<D, Kernel, Nb, Terms>(kl, ph, mb, P, pv, at, first, last, L, S);
            }
        }
    }
    core = L;
    sums = S;
}

// The same, computing the stencil of `self`.
template <int D, class Kernel, class Nb, class Terms>
inline void pairs_with_group(const Kernel& kern, const Physics<D>& ph, float mb,
                             const typename Terms::Params& params, const NeighbourGrid<D>& grid,
                             const ParticleView<D>& pv, const PairSelf<D>& self,
                             CoreSums<D>& core, typename Terms::template Sums<D>& sums) {
    typename NeighbourGrid<D>::Stencil st;
    grid.stencil_of(self.pos, st);
    pairs_with_group<D, Kernel, Nb, Terms>(kern, ph, mb, params, grid, st, pv, self, core, sums);
}

// Reduces the lane sums (fixed order) into particle a's rates; returns its pair count.
template <int D, class Terms>
inline std::uint64_t finish_rates(const typename Terms::Params& params, const CoreSums<D>& L,
                                  const typename Terms::template Sums<D>& sums,
                                  FluidRates<D>& out, float& visc_dt) {
    for (int k = 0; k < D; ++k) out.acc[k] = lane_sum(L.acc[k]);
    out.drho = lane_sum(L.drho);
    visc_dt = std::max(visc_dt, lane_max(L.vdt));
    Terms::finish(params, sums, out);
    return std::uint64_t(lane_sum(L.pairs));
}

}  // namespace surge::solver
