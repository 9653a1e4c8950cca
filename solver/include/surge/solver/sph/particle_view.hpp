// What the pair loops read of the particles: the solver's arrays (sorted by group and
// cell) plus, for the vectorised loops, one padded array per component.
#pragma once

#include "surge/solver/sph/vec.hpp"

#include <cstdint>

namespace surge::solver {

template <int D>
struct ParticleView {
    const VecN<D, double>* pos;
    const VecN<D, float>* vel;
    const float* rho;
    const float* press;
    const std::uint32_t* cell;
    // The same, one array per component, padded by kLanes entries (terms/pair.hpp) that
    // lie far away, so a block of lanes may run past the last particle.
    const double* x[D];
    const float* v[D];
};

struct PairStats {
    float visc_dt = 0;          // max |v_ab·r_ab|/(r² + η²)
    std::uint64_t pairs = 0;
};

}  // namespace surge::solver
