// What the fused pair loop (schemes/pair_loop.hpp) computes once for a pair (a, b) and
// hands to every term, and what the terms hand back (docs/design.md §3, notation).
//
// The loop forms the quotients the terms share once per pair, with two divisions
// (divisions and the square root bound the loop's speed): 1/(|r_ab|² + η²), and
// t = 1/(ρ_b (ρ_a + ρ_b)) giving 1/ρ_b = t (ρ_a + ρ_b) and 1/(ρ_a + ρ_b) = t ρ_b.
//
// A term is a small struct with static, inline hooks (see terms/term.hpp): it reads the
// Pair, adds its contribution to PairRates (the loop applies those to particle a) or to
// lane sums of its own, and finishes them into the particle's FluidRates. A term does not
// know how pairs are found, in which order, or on how many threads.
#pragma once

#include "surge/solver/sph/vec.hpp"

#include <cstdint>

namespace surge::solver {

// The pair loop works on blocks of kLanes consecutive neighbours: every lane is computed
// and the ones outside the support are masked, so the compiler vectorises the block.
// Each lane keeps its own partial sums, added in a fixed order at the end: the order of
// the sums depends only on the particle order, never on the threads.
constexpr int kLanes = 8;

// Sum of the lanes in a fixed pairwise order (the same for every particle and thread),
// which the compiler can vectorise.
inline float lane_sum(const float (&v)[kLanes]) {
    float t[kLanes];
    for (int j = 0; j < kLanes; ++j) t[j] = v[j];
    for (int w = kLanes / 2; w > 0; w /= 2)
        for (int j = 0; j < w; ++j) t[j] += t[j + w];
    return t[0];
}
inline int lane_sum(const int (&v)[kLanes]) {
    int s = 0;
    for (int j = 0; j < kLanes; ++j) s += v[j];
    return s;
}
inline float lane_max(const float (&v)[kLanes]) {
    float m = v[0];
    for (int j = 1; j < kLanes; ++j) m = v[j] > m ? v[j] : m;
    return m;
}

// Which group the neighbours b of a loop belong to (particles are sorted with the
// boundary first, so the two groups are separate index ranges).
struct FluidNeighbours {
    static constexpr bool fluid = true;
    static constexpr int group = 1;
};
struct BoundaryNeighbours {
    static constexpr bool fluid = false;
    static constexpr int group = 0;
};

template <int D>
struct Pair {
    float dx[D];       // r_ab = r_a − r_b
    float dv[D];       // v_ab = v_a − v_b
    float r2;          // |r_ab|²
    float r;           // |r_ab|
    float fac;         // F = (dW/dr)/r, so ∇_a W_ab = F r_ab
    float vr;          // v_ab·r_ab
    float inv_r2eta;   // 1/(|r_ab|² + η²), η² = 0.01 h²
    float vr_r2;       // v_ab·r_ab/(|r_ab|² + η²)
    float rhoa, pra;   // particle a: density, pressure
    float inv_rhoa;    // 1/ρ_a
    float rhob, prb;   // particle b
    float inv_rhob;    // 1/ρ_b
    float inv_rho_sum; // 1/(ρ_a + ρ_b)
    float mb;          // mass of b
    std::uint32_t a, b;  // places of a and b in the sorted arrays (for a term's own fields)
    bool in;           // b lies in the support of a (the lane counts)
};

// A pair's contributions to particle a, applied by the loop where the pair counts.
template <int D>
struct PairRates {
    float grad = 0;     // C in  dv_a/dt −= m_b C ∇_a W_ab  (radial terms share ∇W)
    float acc[D] = {};  // any other acceleration of a
    float drho = 0;     // dρ_a/dt
};

// What particle shifting (terms/shifting.hpp) sums over particle a's neighbours; set by
// its finish(), left unset by schemes without it.
template <int D>
struct ShiftRates {
    VecN<D, float> grad_c;   // ∇C_a = Σ_b V_b ∇_a W_ab
    float div_r;             // ∇·r_a = −Σ_b V_b r_ab·∇_a W_ab
    bool cancelled;          // a wall the mode ignores is within 2h
};

// The rates of fluid particle a once all its pairs are summed.
template <int D>
struct FluidRates {
    VecN<D, float> acc;   // dv_a/dt
    float drho = 0;       // dρ_a/dt
    ShiftRates<D> shift;  // filled only by schemes with shifting
};

}  // namespace surge::solver
