// Cell grid for the neighbour search (docs/design.md §3, §4): cells of size 2h (the kernel
// support), particles reordered by cell with a stable counting sort so that each cell,
// and each row of three neighbouring cells along x, is one contiguous index range.
//
// Particles are sorted by the key  group * ncells + cell  with group 0 for boundary and
// 1 for fluid particles, so boundary and fluid neighbours are separate ranges: a boundary
// particle (DBC continuity, mDBC ghost nodes) visits only fluid, and density diffusion
// variants can skip boundaries without a test per pair. Keys >= 2*ncells are dropped
// (excluded particles). Particles outside the grid are clamped to its edge cells, which
// keeps the search exact (every pair within 2h is still in adjacent cells).
#pragma once

#include "surge/solver/vec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace surge::solver {

template <int D>
class NeighbourGrid {
public:
    NeighbourGrid() = default;
    // Grid covering [lo, hi] with cells of size `cell` (2h).
    void setup(const VecN<D, double>& lo, const VecN<D, double>& hi, double cell) {
        origin_ = lo;
        inv_cell_ = 1.0 / cell;
        ncells_ = 1;
        for (int k = 0; k < D; ++k) {
            n_[k] = std::max(1, int(std::ceil((hi[k] - lo[k]) * inv_cell_)) + 1);
            ncells_ *= std::uint32_t(n_[k]);
        }
        begin_.assign(2 * std::size_t(ncells_) + 1, 0);
    }
    std::uint32_t ncells() const { return ncells_; }
    int n(int k) const { return n_[k]; }

    int coord(double x, int k) const {
        const double c = std::floor((x - origin_[k]) * inv_cell_);
        if (!(c >= 0)) return 0;   // also catches NaN
        return c >= n_[k] ? n_[k] - 1 : int(c);
    }
    std::uint32_t cell_of(const VecN<D, double>& p) const {
        std::uint32_t c = std::uint32_t(coord(p[D - 1], D - 1));
        for (int k = D - 2; k >= 0; --k) c = c * std::uint32_t(n_[k]) + std::uint32_t(coord(p[k], k));
        return c;
    }
    // The cell containing point p, as coordinates.
    void coords_of(const VecN<D, double>& p, int* c) const {
        for (int k = 0; k < D; ++k) c[k] = coord(p[k], k);
    }
    void coords_of_cell(std::uint32_t cell, int* c) const {
        for (int k = 0; k < D; ++k) {
            c[k] = int(cell % std::uint32_t(n_[k]));
            cell /= std::uint32_t(n_[k]);
        }
    }

    // Stable counting sort of `keys` (values < 2*ncells kept, larger dropped). Fills `perm`
    // with the old index of each new slot and returns the number of particles kept.
    std::size_t sort(const std::vector<std::uint32_t>& keys, std::vector<std::uint32_t>& perm) {
        const std::size_t nk = 2 * std::size_t(ncells_);
        std::fill(begin_.begin(), begin_.end(), 0);
        std::size_t kept = 0;
        for (std::uint32_t k : keys)
            if (k < nk) {
                ++begin_[k + 1];
                ++kept;
            }
        for (std::size_t i = 0; i < nk; ++i) begin_[i + 1] += begin_[i];
        perm.resize(kept);
        cursor_.assign(begin_.begin(), begin_.end() - 1);
        for (std::size_t i = 0; i < keys.size(); ++i)
            if (keys[i] < nk) perm[cursor_[keys[i]]++] = std::uint32_t(i);
        return kept;
    }
    std::uint32_t group_begin(int group) const { return begin_[std::size_t(group) * ncells_]; }
    std::uint32_t group_end(int group) const { return begin_[std::size_t(group + 1) * ncells_]; }

    // Calls fn(first, last) for every contiguous range of `group` particles in the 3^D
    // cells around cell coordinates c (one range per row of cells along x).
    template <class Fn>
    void for_each_range(const int* c, int group, Fn&& fn) const {
        const std::uint32_t* b = begin_.data() + std::size_t(group) * ncells_;
        const int x0 = std::max(c[0] - 1, 0), x1 = std::min(c[0] + 1, n_[0] - 1);
        if constexpr (D == 2) {
            for (int z = std::max(c[1] - 1, 0); z <= std::min(c[1] + 1, n_[1] - 1); ++z) {
                const std::uint32_t row = std::uint32_t(z) * std::uint32_t(n_[0]);
                const std::uint32_t first = b[row + x0], last = b[row + x1 + 1];
                if (first < last) fn(first, last);
            }
        } else {
            for (int z = std::max(c[2] - 1, 0); z <= std::min(c[2] + 1, n_[2] - 1); ++z)
                for (int y = std::max(c[1] - 1, 0); y <= std::min(c[1] + 1, n_[1] - 1); ++y) {
                    const std::uint32_t row =
                        (std::uint32_t(z) * std::uint32_t(n_[1]) + std::uint32_t(y)) *
                        std::uint32_t(n_[0]);
                    const std::uint32_t first = b[row + x0], last = b[row + x1 + 1];
                    if (first < last) fn(first, last);
                }
        }
    }
    std::size_t memory_bytes() const { return (begin_.capacity() + cursor_.capacity()) * 4; }

private:
    VecN<D, double> origin_{};
    double inv_cell_ = 1;
    int n_[D] = {};
    std::uint32_t ncells_ = 0;
    std::vector<std::uint32_t> begin_;   // 2*ncells + 1 prefix sums
    std::vector<std::uint32_t> cursor_;
};

}  // namespace surge::solver
