// The particles of a simulation as a structure of arrays, in the solver's coordinates
// (D = 2: x-z plane), kept sorted by (group, cell) by the solver (neighbour_grid.hpp).
#pragma once

#include "surge/core/case_model.hpp"
#include "surge/solver/sph/vec.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace surge::solver {

template <int D>
struct ParticleSoA {
    std::vector<VecN<D, double>> pos;
    std::vector<VecN<D, float>> vel;
    std::vector<float> rho;
    std::vector<std::uint32_t> id;
    std::vector<ParticleType> type;
    std::vector<std::uint16_t> mk;
    std::vector<VecN<D, float>> normal;
    std::vector<std::int32_t> ref;        // moving particles: slot in the motion tables, else -1
    std::vector<VecN<D, float>> vel_m1;   // Verlet: previous step
    std::vector<float> rho_m1;
    std::size_t size() const { return id.size(); }
    void resize(std::size_t n);
    // Applies new[i] = old[perm[i]] to every array; `tmp` is reused scratch.
    void permute(const std::vector<std::uint32_t>& perm, std::vector<unsigned char>& tmp);
    std::size_t memory_bytes() const;
};

}  // namespace surge::solver
