// The particle interaction (docs/design.md §3): momentum, continuity, viscosity and density
// diffusion, gathered per particle a over its neighbours b (each thread writes only its own
// particles, so the result does not depend on the thread count).
//
//   dv_a/dt = −Σ_b m_b [(p_a + p_b)/(ρ_a ρ_b) + Π_ab] ∇_a W_ab + g                  (Monaghan 1992)
//   Π_ab    = −α c0 μ_ab / ρ̄_ab if v_ab·r_ab < 0,  μ_ab = h v_ab·r_ab/(r² + η²)    (artificial)
//   laminar: + Σ_b m_b 4ν (r_ab·∇_a W_ab)/((ρ_a + ρ_b)(r² + η²)) v_ab               (Lo & Shao 2002)
//   dρ_a/dt = Σ_b m_b (ρ_a/ρ_b) v_ab·∇_a W_ab + D_a
//   D_a     = 2δ h c0 Σ_b ψ_ab (r_ab·∇_a W_ab)/(r² + η²) m_b/ρ_b,
//             ψ = ρ_a − ρ_b (Molteni & Colagrossi 2009, DensityDT 1) or
//             ψ = ρ_a − ρ_b + ρ0[(1 + ρ0 g z_ab/B)^(1/γ) − 1] (Fourtakas et al. 2019, 2 and 3).
// The kernel gives F = (dW/dr)/r so ∇_a W_ab = F r_ab. r_ab is formed in double (positions
// are double) and the rest of the pair is float.
#pragma once

#include "surge/solver/neighbour_grid.hpp"
#include "surge/solver/physics.hpp"

#include <cmath>
#include <cstdint>
#include <type_traits>

namespace surge::solver {

template <int D>
struct ParticleView {
    const VecN<D, double>* pos;
    const VecN<D, float>* vel;
    const float* rho;
    const float* press;
    const std::uint32_t* cell;
    // The same, one array per component, padded by kLanes entries (for the pair loop).
    const double* x[D];
    const float* v[D];
};

struct PairStats {
    float visc_dt = 0;          // max |v_ab·r_ab|/(r² + η²)
    std::uint64_t pairs = 0;
};

// The pair loop works on blocks of kLanes consecutive neighbours (a contiguous row of
// cells), computes every lane and masks the ones outside the support, so the compiler
// vectorises it; each lane keeps its own partial sums, added in a fixed order at the end.
// The order of the sums depends only on the particle order, never on the threads.
constexpr int kLanes = 16;

template <int D>
struct LaneSums {
    float acc[D][kLanes];
    float ar[kLanes], ddt[kLanes], vdt[kLanes];
    int pairs[kLanes], bound_pairs[kLanes];
    LaneSums() {
        for (int j = 0; j < kLanes; ++j) {
            for (int k = 0; k < D; ++k) acc[k][j] = 0;
            ar[j] = ddt[j] = vdt[j] = 0;
            pairs[j] = bound_pairs[j] = 0;
        }
    }
};

// Ddt: 0 none, 1 Molteni & Colagrossi, 2 Fourtakas (series), 3 Fourtakas (pow).
template <int D, class Kernel, bool FluidB, bool Artificial, int Ddt>
inline void pair_rows(const Kernel& kern, const Physics<D>& ph, const ParticleView<D>& pv,
                      const double* pa, const float* va, float rhoa, float pra,
                      std::uint32_t first, std::uint32_t last, LaneSums<D>& sums) {
    // Everything the loop reads is copied to locals (constants, restrict pointers, the lane
    // sums): nothing can alias, so the compiler keeps it in registers and vectorises.
    const Kernel kl = kern;
    const float mb = FluidB ? ph.mass_fluid : ph.mass_bound;
    const float visco = FluidB ? ph.visco : ph.visco * ph.visco_bound_factor;
    const float visc_coef = -visco * ph.c0 * ph.h * 2.f;   // Π = visc_coef μ'/(ρa + ρb)
    const float lam_coef = mb * 4.f * visco;
    const float s2 = ph.support2, eta2 = ph.eta2;
    const float rho0 = ph.rho0, gz = ph.ddt_gz, ga = ph.inv_gamma;
    const float c2 = ga * (ga - 1) / 2, c3 = c2 * (ga - 2) / 3, c4 = c3 * (ga - 3) / 4;
    // Named pointers per component (an array of pointers defeats the vectoriser).
    const double* __restrict X0 = pv.x[0];
    const double* __restrict X1 = pv.x[1];
    const double* __restrict X2 = pv.x[D - 1];
    const float* __restrict V0 = pv.v[0];
    const float* __restrict V1 = pv.v[1];
    const float* __restrict V2 = pv.v[D - 1];
    const double P0 = pa[0], P1 = pa[1], P2 = pa[D - 1];
    const float VA0 = va[0], VA1 = va[1], VA2 = va[D - 1];
    const float* __restrict RHO = pv.rho;
    const float* __restrict PR = pv.press;
    LaneSums<D> L = sums;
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
            float dx[D], dv[D];
            dx[0] = float(P0 - x0[j]);
            dx[1] = float(P1 - x1[j]);
            if constexpr (D == 3) dx[2] = float(P2 - x2[j]);
            float r2 = dx[0] * dx[0];
            for (int k = 1; k < D; ++k) r2 += dx[k] * dx[k];
            const bool in = (j < nvalid) & (r2 < s2) & (r2 >= 1e-18f);
            const float fac = kl.fac_inside(std::sqrt(r2));
            dv[0] = VA0 - v0[j];
            dv[1] = VA1 - v1[j];
            if constexpr (D == 3) dv[2] = VA2 - v2[j];
            float vr = dv[0] * dx[0];
            for (int k = 1; k < D; ++k) vr += dv[k] * dx[k];
            const float rhob = rh[j];
            const float inv_rhob = 1.f / rhob;
            const float dot_rr2 = vr / (r2 + eta2);
            // Momentum: pressure and artificial viscosity share the kernel gradient.
            float coef = (pra + pr[j]) * inv_rhob / rhoa;
            if constexpr (Artificial) {
                const float pi = visc_coef * dot_rr2 / (rhoa + rhob);
                coef += vr < 0 ? pi : 0.f;
            }
            const float mcf = in ? mb * coef * fac : 0.f;
            for (int k = 0; k < D; ++k) L.acc[k][j] -= mcf * dx[k];
            if constexpr (!Artificial) {
                // Lo & Shao laminar term, r_ab·∇W = F r².
                const float lam = lam_coef * fac * r2 / ((rhoa + rhob) * (r2 + eta2));
                const float lm = in ? lam : 0.f;
                for (int k = 0; k < D; ++k) L.acc[k][j] += lm * dv[k];
            }
            // Continuity.
            const float arv = mb * rhoa * inv_rhob * fac * vr;
            L.ar[j] += in ? arv : 0.f;
            const float avr = std::fabs(dot_rr2);
            L.vdt[j] = std::max(L.vdt[j], in ? avr : 0.f);
            L.pairs[j] += in ? 1 : 0;
            if constexpr (!FluidB) L.bound_pairs[j] += in ? 1 : 0;
            // Density diffusion over fluid neighbours.
            if constexpr (FluidB && Ddt != 0) {
                float psi = rhoa - rhob;
                if constexpr (Ddt == 2) {
                    // ρ0[(1 + x)^(1/γ) − 1], x = ρ0 g z_ab / B, by its series (Physics).
                    const float x = gz * dx[D - 1];
                    psi += rho0 * (x * (ga + x * (c2 + x * (c3 + x * c4))));
                }
                if constexpr (Ddt == 3) psi += ph.hydrostatic_drho(dx[D - 1]);
                const float dd = psi * fac * r2 / (r2 + eta2) * (mb * inv_rhob);
                L.ddt[j] += in ? dd : 0.f;
            }
        }
    }
    sums = L;
}

template <int D, class Kernel, bool Artificial, int Ddt>
inline void fluid_interaction_t(const Kernel& kern, const Physics<D>& ph,
                                const NeighbourGrid<D>& grid, const ParticleView<D>& pv,
                                std::uint32_t a, VecN<D, float>& ace_out, float& ar_out,
                                PairStats& st) {
    int c[D];
    grid.coords_of_cell(pv.cell[a], c);
    double pa[D];
    float va[D];
    for (int k = 0; k < D; ++k) {
        pa[k] = pv.x[k][a];
        va[k] = pv.v[k][a];
    }
    const float rhoa = pv.rho[a], pra = pv.press[a];
    LaneSums<D> L;
    grid.for_each_range(c, 1, [&](std::uint32_t f, std::uint32_t l) {
        pair_rows<D, Kernel, true, Artificial, Ddt>(kern, ph, pv, pa, va, rhoa, pra, f, l, L);
    });
    grid.for_each_range(c, 0, [&](std::uint32_t f, std::uint32_t l) {
        pair_rows<D, Kernel, false, Artificial, 0>(kern, ph, pv, pa, va, rhoa, pra, f, l, L);
    });
    int bound_pairs = 0;   // boundary neighbours within 2h (DensityDT 1 and 2 skip them)
    VecN<D, float> acc = VecN<D, float>::zero();
    float ar = 0, ddt = 0, vdt = st.visc_dt;
    std::uint64_t pairs = 0;
    for (int j = 0; j < kLanes; ++j) {
        for (int k = 0; k < D; ++k) acc[k] += L.acc[k][j];
        ar += L.ar[j];
        ddt += L.ddt[j];
        vdt = std::max(vdt, L.vdt[j]);
        pairs += std::uint64_t(L.pairs[j]);
        bound_pairs += L.bound_pairs[j];
    }
    const bool bound_near = bound_pairs > 0;
    // DensityDT 1 and 2 act only away from boundaries; 3 everywhere.
    if (ph.ddt == 3 || (ph.ddt != 0 && !bound_near)) ar += ph.ddt_coef * ddt;
    for (int k = 0; k < D; ++k) acc[k] += ph.gravity[k];
    ace_out = acc;
    ar_out = ar;
    st.visc_dt = vdt;
    st.pairs += pairs;
}

// Forces on fluid particle a: dispatches on the viscosity and diffusion variants so the
// pair loop has no run-time switches.
template <int D, class Kernel>
inline void fluid_interaction(const Kernel& kern, const Physics<D>& ph,
                              const NeighbourGrid<D>& grid, const ParticleView<D>& pv,
                              std::uint32_t a, VecN<D, float>& ace_out, float& ar_out,
                              PairStats& st) {
    const int ddt = ph.ddt == 0 ? 0 : (ph.ddt == 1 ? 1 : (ph.ddt_series ? 2 : 3));
    const bool art = ph.viscosity == Viscosity::Artificial;
    auto go = [&](auto art_c, auto ddt_c) {
        fluid_interaction_t<D, Kernel, decltype(art_c)::value, decltype(ddt_c)::value>(
            kern, ph, grid, pv, a, ace_out, ar_out, st);
    };
    using T = std::true_type;
    using F = std::false_type;
    switch (ddt) {
        case 0: art ? go(T{}, std::integral_constant<int, 0>{}) : go(F{}, std::integral_constant<int, 0>{}); break;
        case 1: art ? go(T{}, std::integral_constant<int, 1>{}) : go(F{}, std::integral_constant<int, 1>{}); break;
        case 2: art ? go(T{}, std::integral_constant<int, 2>{}) : go(F{}, std::integral_constant<int, 2>{}); break;
        default: art ? go(T{}, std::integral_constant<int, 3>{}) : go(F{}, std::integral_constant<int, 3>{}); break;
    }
}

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
