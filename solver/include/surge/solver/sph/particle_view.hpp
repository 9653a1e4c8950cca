// What the pair loops read of the particles: one padded array per component (positions,
// velocities) and the densities and pressures, all padded (particles.hpp), sorted by
// group and cell.
#pragma once

#include "surge/solver/sph/vec.hpp"

#include <cstdint>

namespace surge::solver {

template <int D>
struct ParticleView {
    const double* x[D];
    const float* v[D];
    const float* rho;
    const float* press;
    VecN<D, double> pos(std::uint32_t i) const {
        VecN<D, double> r;
        for (int k = 0; k < D; ++k) r[k] = x[k][i];
        return r;
    }
};

struct PairStats {
    float visc_dt = 0;          // max |v_ab·r_ab|/(r² + η²)
    std::uint64_t pairs = 0;
};

}  // namespace surge::solver
