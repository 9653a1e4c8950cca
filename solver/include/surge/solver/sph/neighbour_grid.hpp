// Cell grid for the neighbour search (docs/solver.md, data layout).
//
// Particles are reordered by cell with a stable counting sort on the key
// group * ncells + cell (group 0 boundary, 1 fluid), so each row of cells along x is one
// contiguous index range per group: a boundary particle (DBC continuity, mDBC ghost
// nodes) visits only fluid, and density-diffusion variants skip boundaries without a test
// per pair. Keys >= 2*ncells are dropped (excluded particles).
//
// Cells are support/k wide (k = cells per support, 2 by default) and the search for a
// point p visits, row by row, only the cells that meet the ball of radius
// support + drift around p: with cells of h that is ~60 % of the candidates of a 3^D
// stencil of 2h cells in 2-D and ~35 % in 3-D (docs/decisions.md). `drift` is how far any
// particle has moved since the sort: cells are assigned at the sort, so a particle b now
// within `support` of p was within support + drift of p then, and the search stays exact
// at positions reached after the sort (the symplectic corrector's). Particles outside the
// grid are clamped into its edge cells, whose slabs extend to infinity for the search.
//
// Periodic axes (DualSPHysics XPeriodicInc*, YPeriodicInc*, ZPeriodicInc*; docs/design.md
// §3): along such an axis k the grid covers exactly one period [lo, lo + L), the solver
// wraps positions into it at every sort, and the search of a point p near an edge also
// visits p's image p ± T_k, T_k = L e_k - inc_k: the increment inc_k (along axes that are
// not periodic) is how far a particle leaving through the upper edge moves along the
// others when it comes back through the lower one (DualSPHysics' PeriXinc). A row of cells
// that crosses a periodic edge is split into parts, each carrying the image shift that the
// pair loops add to p (once per row, so a pair costs nothing more); a neighbour is then
// found in exactly one part as long as L >= 2 radius (make_periodic asks for 2.5 supports).
#pragma once

#include "surge/solver/sph/vec.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace surge::solver {

template <int D>
class NeighbourGrid {
public:
    static constexpr int kCellsPerSupport = 2;

    NeighbourGrid() = default;
    // Grid covering [lo, hi] for a kernel support `support`, cells of support/k.
    void setup(const VecN<D, double>& lo, const VecN<D, double>& hi, double support,
               int cells_per_support = kCellsPerSupport) {
        origin_ = lo;
        top_ = hi;
        support_ = support;
        cell_ = support / cells_per_support;
        inv_cell_ = 1.0 / cell_;
        ncells_ = 1;
        for (int k = 0; k < D; ++k) {
            n_[k] = std::max(1, int(std::ceil((hi[k] - lo[k]) * inv_cell_)) + 1);
            ncells_ *= std::uint32_t(n_[k]);
        }
        begin_.assign(2 * std::size_t(ncells_) + 1, 0);
        drift_ = 0;
        any_periodic_ = false;
        for (int k = 0; k < D; ++k) periodic_[k] = false;
        set_image_shifts();
    }
    // Makes axis k periodic with the period hi - lo of setup(): positions must then be kept
    // in [lo, hi) at every sort (wrap()). The period must be at least 2.5 supports (two
    // search radii with the largest drift the stencil allows). `inc` (D values, or none)
    // is the increment along the other axes, which must not be periodic.
    void make_periodic(int k, const double* inc = nullptr) {
        const double period = top_[k] - origin_[k];
        if (!(period >= 2.5 * support_))
            throw std::invalid_argument("neighbour grid: a periodic period must be at least 2.5 kernel supports");
        periodic_[k] = true;
        any_periodic_ = true;
        for (int m = 0; m < D; ++m) inc_[k][m] = (inc && m != k) ? inc[m] : 0.0;
        any_increment_ = false;
        for (int a = 0; a < D; ++a)
            for (int m = 0; m < D; ++m) {
                if (inc_[a][m] == 0) continue;
                if (periodic_[m])
                    throw std::invalid_argument("neighbour grid: a periodic increment along a periodic axis");
                any_increment_ = true;
            }
        set_image_shifts();
    }
    bool periodic(int k) const { return periodic_[k]; }
    bool any_periodic() const { return any_periodic_; }
    double period(int k) const { return top_[k] - origin_[k]; }
    // x along periodic axis k brought into [lo, lo + L).
    double wrap(double x, int k) const { return wrapped(x, k).first; }
    // The point p (D values) brought into the period along every periodic axis, moved by
    // the increments of the periods it crossed.
    void wrap(double* p) const {
        for (int k = 0; k < D; ++k) {
            if (!periodic_[k]) continue;
            const auto [w, periods] = wrapped(p[k], k);
            p[k] = w;
            if (periods != 0)
                for (int m = 0; m < D; ++m)
                    if (m != k) p[m] += periods * inc_[k][m];
        }
    }
    // The shift of a row's image (Stencil::image): out = p + shift, D components.
    const double* image_shift(int image) const { return shift_[image]; }
    std::uint32_t ncells() const { return ncells_; }
    int n(int k) const { return n_[k]; }
    double cell_size() const { return cell_; }
    // How far any particle may have moved since the last sort (0 right after it).
    void set_drift(double d) { drift_ = d; }
    double drift() const { return drift_; }
    // The search radius: support + drift, grown by a relative 1e-9 so that rounding in
    // the slab distances can only add cells.
    double radius() const { return (support_ + drift_) * (1 + 1e-9); }

    int coord(double x, int k) const {
        const double c = std::floor((x - origin_[k]) * inv_cell_);
        if (!(c >= 0)) return 0;   // also catches NaN
        return c >= n_[k] ? n_[k] - 1 : int(c);
    }
    std::uint32_t cell_of(const double* p) const {
        std::uint32_t c = std::uint32_t(coord(p[D - 1], D - 1));
        for (int k = D - 2; k >= 0; --k) c = c * std::uint32_t(n_[k]) + std::uint32_t(coord(p[k], k));
        return c;
    }
    std::uint32_t cell_of(const VecN<D, double>& p) const { return cell_of(p.v); }

    // Stable counting sort of `keys` (values < 2*ncells kept, larger dropped). Fills `perm`
    // with the old index of each new slot and returns the number of particles kept. The
    // result is the unique stable order, whatever the number of threads.
    std::size_t sort(const std::vector<std::uint32_t>& keys, std::vector<std::uint32_t>& perm);

    std::uint32_t group_begin(int group) const { return begin_[std::size_t(group) * ncells_]; }
    std::uint32_t group_end(int group) const { return begin_[std::size_t(group + 1) * ncells_]; }

    // The rows of cells that meet the ball of radius() around a point: per row (along x),
    // its first and last cell, and the image of the point the row is searched from (0: the
    // point itself; see image_shift). The same rows serve both groups.
    struct Stencil {
        // k <= 3 and drift <= support/4 need at most 9 x 9 rows; a periodic x splits each in two.
        static constexpr int kMax = 2 * 81;
        int rows = 0;
        std::uint32_t c0[kMax], c1[kMax];
        std::uint8_t image[kMax];
    };
    // Inlined into the pair and mDBC loops as before periodic axes existed (out of line,
    // it cost ~10 % of the 2-D interaction, measured); the periodic variant stays out of line.
    [[gnu::always_inline]] inline void stencil_of(const double* p, Stencil& s) const {
        if (any_periodic_) [[unlikely]] {
            periodic_stencil_of(p, s);
            return;
        }
        const double r = radius();
        s.rows = 0;
        add_rows<false>(p, 0, r, r * r, s);
    }
    // Index of the first particle of each cell of `group` (ncells + 1 entries).
    const std::uint32_t* cell_begin(int group) const {
        return begin_.data() + std::size_t(group) * ncells_;
    }
    // Calls fn(first, last, shift) for every non-empty contiguous range of `group`
    // particles in the rows of the stencil, `shift` being the row's image shift (D values,
    // to add to the point searched from). fn(first, last) is accepted on grids without
    // periodic axes.
    template <class Fn>
    void for_each_range(const Stencil& s, int group, Fn&& fn) const {
        constexpr bool with_shift =
            std::is_invocable_v<Fn&, std::uint32_t, std::uint32_t, const double*>;
        if constexpr (!with_shift)
            if (any_periodic_) throw_needs_shift();
        const std::uint32_t* b = cell_begin(group);
        for (int i = 0; i < s.rows; ++i) {
            const std::uint32_t first = b[s.c0[i]], last = b[s.c1[i] + 1];
            if (first < last) {
                if constexpr (with_shift) fn(first, last, shift_[s.image[i]]);
                else fn(first, last);
            }
        }
    }
    template <class Fn>
    void for_each_range(const double* p, int group, Fn&& fn) const {
        Stencil s;
        stencil_of(p, s);
        for_each_range(s, group, fn);
    }
    template <class Fn>
    void for_each_range(const VecN<D, double>& p, int group, Fn&& fn) const {
        for_each_range(p.v, group, fn);
    }
    std::size_t memory_bytes() const {
        return (begin_.capacity() + count_.capacity() + scratch_.capacity()) * 4 +
               reach_.capacity() + reach_tmp_.capacity();
    }

    // Marks every cell within kReachCells cells (along each axis) of a cell that holds a
    // particle of `group`, after a sort (not on grids with periodic increments). A point
    // whose cell is unmarked has no such particle within kReachCells cell sizes, hence none
    // within radius() while radius() stays below that: the wall particles that no fluid reaches (most of a 3-D flume's) skip their
    // search at the cost of one byte read. Exact: where the mark says "maybe", the search
    // runs as before. Without a marking (or past the reach) every point may be reached.
    static constexpr int kReachCells = 3;   // cells of support/2: support + drift up to support/2
    void mark_reach(int group);
    bool may_reach(const double* p) const {
        if (reach_.empty() || radius() > kReachCells * cell_) return true;
        if (any_periodic_)   // outside the period (a ghost node past the edge): not clamped
            for (int k = 0; k < D; ++k)
                if (periodic_[k] && !(p[k] >= origin_[k] && p[k] < top_[k])) return true;
        return reach_[cell_of(p)] != 0;
    }
    bool may_reach(const VecN<D, double>& p) const { return may_reach(p.v); }

private:
    // Appends the rows of cells that meet the ball of radius r (r2 = r^2) around q, searched
    // from image `img`. With Periodic, a row along a periodic x is kept only where its own
    // extent meets the period (the image on the other side holds the rest).
    template <bool Periodic>
    [[gnu::always_inline]] inline void add_rows(const double* q, std::uint8_t img, double r, double r2,
                                                Stencil& s) const {
        auto add_row = [&](std::uint32_t row, double w2) {
            if (w2 < 0) return;
            const double w = std::sqrt(w2);
            if constexpr (Periodic)
                if (periodic_[0] && !(q[0] + w >= origin_[0] && q[0] - w < top_[0])) return;
            if (s.rows == Stencil::kMax) throw_stencil_overflow();
            s.c0[s.rows] = row + std::uint32_t(coord(q[0] - w, 0));
            s.c1[s.rows] = row + std::uint32_t(coord(q[0] + w, 0));
            s.image[s.rows] = img;
            ++s.rows;
        };
        const int z0 = coord(q[D - 1] - r, D - 1), z1 = coord(q[D - 1] + r, D - 1);
        for (int z = z0; z <= z1; ++z) {
            const double gz = slab_gap(q[D - 1], z, D - 1);
            if constexpr (D == 2) {
                add_row(std::uint32_t(z) * std::uint32_t(n_[0]), r2 - gz * gz);
            } else {
                const int y0 = coord(q[1] - r, 1), y1 = coord(q[1] + r, 1);
                for (int y = y0; y <= y1; ++y) {
                    const double gy = slab_gap(q[1], y, 1);
                    add_row((std::uint32_t(z) * std::uint32_t(n_[1]) + std::uint32_t(y)) * std::uint32_t(n_[0]),
                            r2 - gz * gz - gy * gy);
                }
            }
        }
    }
    // x brought into [lo, lo + L) along periodic axis k, and how many periods it moved
    // down (positive: it had left through the upper edge).
    std::pair<double, double> wrapped(double x, int k) const {
        const double lo = origin_[k], len = top_[k] - lo;
        if (x >= lo && x < lo + len) return {x, 0.0};
        double periods = std::floor((x - lo) / len);
        double w = x - len * periods;
        if (w >= lo + len) {   // rounding at the upper edge
            w -= len;
            periods += 1;
        }
        return {w < lo ? lo : w, periods};
    }
    [[noreturn]] static void throw_stencil_overflow() {
        throw std::logic_error("neighbour grid: search radius too large for the cell size "
                               "(drift above a quarter of the support)");
    }
    [[noreturn]] static void throw_needs_shift() {
        throw std::logic_error("neighbour grid: a search on a periodic grid must apply the row shifts");
    }
    // shift_[image]: image = sum over axes of digit_k 3^k, digit 0 none, 1 +T_k, 2 -T_k,
    // T_k = L_k e_k - inc_k.
    static constexpr int kImages = D == 2 ? 9 : 27;
    void set_image_shifts() {
        for (int img = 0; img < kImages; ++img) {
            for (int m = 0; m < D; ++m) shift_[img][m] = 0;
            int rest = img;
            for (int k = 0; k < D; ++k, rest /= 3) {
                const int digit = rest % 3;
                if (digit == 0) continue;
                const double sign = digit == 1 ? 1.0 : -1.0;
                for (int m = 0; m < D; ++m) shift_[img][m] += sign * (m == k ? period(k) : -inc_[k][m]);
            }
        }
    }
    // The images of coordinate x along axis k whose ball of radius r meets the grid's
    // period: fills shift digits and returns how many (1 on a non-periodic axis).
    int images_along(double x, double r, int k, int* digit) const {
        if (!periodic_[k]) {
            digit[0] = 0;
            return 1;
        }
        const double lo = origin_[k], hi = top_[k];
        int m = 0;
        if (x + r >= lo && x - r < hi) digit[m++] = 0;
        if (x - r < lo) digit[m++] = 1;     // searched from x + T_k
        if (x + r >= hi) digit[m++] = 2;    // searched from x - T_k
        return m;
    }
    // stencil_of on a grid with periodic axes: for every image q = p + shift of p whose
    // ball meets the period along each periodic axis (an increment moves q along the
    // others), q's rows; along a periodic x a row is kept only where its own extent meets
    // the period, and along periodic y, z the rows stop at the period's edges.
    [[gnu::noinline]] void periodic_stencil_of(const double* p, Stencil& s) const {
        const double r = radius(), r2 = r * r;
        s.rows = 0;
        int dx[3], dy[3] = {0}, dz[3];
        const int mz = images_along(p[D - 1], r, D - 1, dz);
        const int my = D == 3 ? images_along(p[1], r, 1, dy) : 1;
        const int mx = images_along(p[0], r, 0, dx);
        for (int iz = 0; iz < mz; ++iz)
            for (int iy = 0; iy < my; ++iy)
                for (int ix = 0; ix < mx; ++ix) {
                    const int img = dx[ix] + 3 * (D == 3 ? dy[iy] : dz[iz]) + (D == 3 ? 9 * dz[iz] : 0);
                    double q[D];
                    for (int k = 0; k < D; ++k) q[k] = p[k] + shift_[img][k];
                    add_rows<true>(q, std::uint8_t(img), r, r2, s);
                }
    }
    // Distance from x to the slab of cells c along axis k; the edge slabs are open.
    double slab_gap(double x, int c, int k) const {
        const double lo = origin_[k] + c * cell_, hi = lo + cell_;
        if (x < lo && c > 0) return lo - x;
        if (x > hi && c < n_[k] - 1) return x - hi;
        return 0;
    }

    VecN<D, double> origin_{}, top_{};
    bool periodic_[D] = {};
    bool any_periodic_ = false, any_increment_ = false;
    double inc_[D][D] = {};   // inc_[k]: periodic axis k's increment along the others
    double shift_[kImages][D] = {};
    double support_ = 1, cell_ = 1, inv_cell_ = 1, drift_ = 0;
    int n_[D] = {};
    std::uint32_t ncells_ = 0;
    std::vector<std::uint32_t> begin_;     // 2*ncells + 1 prefix sums
    std::vector<std::uint32_t> count_;     // sort: per thread and block
    std::vector<std::uint32_t> scratch_;   // sort: indices grouped by block
    std::vector<std::uint8_t> reach_, reach_tmp_;   // mark_reach: per cell, 1 = maybe reached
};

// Occupancy of `group`'s cells, dilated by kReachCells along each axis in turn (a box
// dilation is separable): per line of cells, a running count over the window [i-R, i+R],
// which wraps around along a periodic axis (a point near one edge is reached from the other).
template <int D>
void NeighbourGrid<D>::mark_reach(int group) {
    // Across an edge with an increment, neighbouring cells are not a box's: no marking,
    // every point may be reached (exact, only slower for the walls no fluid reaches).
    if (any_increment_) {
        reach_.clear();
        return;
    }
    const std::uint32_t* b = cell_begin(group);
    const std::int64_t nc = ncells_;
    reach_.resize(std::size_t(nc));
    reach_tmp_.resize(std::size_t(nc));
#pragma omp parallel for schedule(static) if (nc > 65536)
    for (std::int64_t c = 0; c < nc; ++c) reach_[std::size_t(c)] = b[c + 1] > b[c] ? 1 : 0;
    constexpr int R = kReachCells;
    std::int64_t stride = 1;
    for (int axis = 0; axis < D; ++axis) {
        const std::int64_t len = n_[axis], lines = nc / len;
        const std::uint8_t* src = reach_.data();
        std::uint8_t* dst = reach_tmp_.data();
#pragma omp parallel for schedule(static) if (nc > 65536)
        for (std::int64_t l = 0; l < lines; ++l) {
            // Line l: cells first + i*stride, i < len (first: l's position among the others).
            const std::int64_t first = (l / stride) * stride * len + l % stride;
            if (periodic_[axis]) {
                // The window wraps around the period. The cells run past it (the last one
                // partly, plus one: len cells of c cover L + c to L + 2c), so across the
                // edge two cells of index distance d are as little as (d - 3) c apart: the
                // wrapped part of the window reaches R + 2 cells.
                for (std::int64_t i = 0; i < len; ++i) {
                    std::uint8_t any = 0;
                    for (std::int64_t o = -(R + 2); o <= R + 2; ++o) {
                        const std::int64_t j = i + o;
                        if (j >= 0 && j < len) any |= (o >= -R && o <= R) ? src[first + j * stride] : 0;
                        else any |= src[first + ((j % len + len) % len) * stride];
                    }
                    dst[first + i * stride] = any;
                }
                continue;
            }
            int count = 0;   // occupied cells in [i - R, i + R] ∩ [0, len)
            for (std::int64_t i = 0; i < std::min<std::int64_t>(R, len); ++i) count += src[first + i * stride];
            for (std::int64_t i = 0; i < len; ++i) {
                if (i + R < len) count += src[first + (i + R) * stride];
                dst[first + i * stride] = count > 0 ? 1 : 0;
                if (i - R >= 0) count -= src[first + (i - R) * stride];
            }
        }
        reach_.swap(reach_tmp_);
        stride *= len;
    }
}

// Two-level counting sort: keys are cut into blocks of consecutive keys; each thread
// counts its share of the input (contiguous index ranges, in order) per block, the
// indices are scattered block by block (within a block in input order), then every block
// is counting-sorted by key on its own. Stable at both levels, so the order is the unique
// stable one; memory is the input plus threads x blocks counters.
template <int D>
std::size_t NeighbourGrid<D>::sort(const std::vector<std::uint32_t>& keys,
                                   std::vector<std::uint32_t>& perm) {
    const std::size_t n = keys.size();
    const std::uint32_t nk = 2 * ncells_;
    const std::uint32_t nblocks = std::min<std::uint32_t>(nk, 4096);
    const std::uint32_t bsize = (nk + nblocks - 1) / nblocks;
    const int nt = n > 16384 ? omp_get_max_threads() : 1;
    const std::size_t stride = std::size_t(nblocks) + 1;   // last slot: dropped keys
    count_.assign(std::size_t(nt) * stride, 0);
    auto block_of = [&](std::uint32_t k) { return k < nk ? k / bsize : nblocks; };
    auto chunk = [&](int t) { return std::size_t(double(n) * t / nt); };
#pragma omp parallel num_threads(nt)
    {
        const int t = omp_get_thread_num();
        std::uint32_t* cnt = count_.data() + std::size_t(t) * stride;
        for (std::size_t i = chunk(t); i < chunk(t + 1); ++i) ++cnt[block_of(keys[i])];
    }
    // Offsets: block-major, thread-minor, so that each block's indices stay in input order.
    std::vector<std::uint32_t> block_start(nblocks + 2, 0);
    {
        std::uint32_t off = 0;
        for (std::uint32_t blk = 0; blk <= nblocks; ++blk) {
            block_start[blk] = off;
            for (int t = 0; t < nt; ++t) {
                std::uint32_t& c = count_[std::size_t(t) * stride + blk];
                const std::uint32_t cnum = c;
                c = off;
                off += cnum;
            }
        }
        block_start[nblocks + 1] = off;
    }
    scratch_.resize(n);
#pragma omp parallel num_threads(nt)
    {
        const int t = omp_get_thread_num();
        std::uint32_t* cur = count_.data() + std::size_t(t) * stride;
        for (std::size_t i = chunk(t); i < chunk(t + 1); ++i)
            scratch_[cur[block_of(keys[i])]++] = std::uint32_t(i);
    }
    const std::size_t kept = block_start[nblocks];
    perm.resize(kept);
    begin_[nk] = std::uint32_t(kept);
#pragma omp parallel num_threads(nt)
    {
        std::vector<std::uint32_t> local(bsize + 1);
#pragma omp for schedule(dynamic, 16)
        for (std::uint32_t blk = 0; blk < nblocks; ++blk) {
            const std::uint32_t k0 = blk * bsize, k1 = std::min(nk, k0 + bsize);
            const std::uint32_t s = block_start[blk], e = block_start[blk + 1];
            std::fill(local.begin(), local.end(), 0);
            for (std::uint32_t j = s; j < e; ++j) ++local[keys[scratch_[j]] - k0 + 1];
            for (std::uint32_t k = k0; k < k1; ++k) {
                local[k - k0 + 1] += local[k - k0];
                begin_[k] = s + local[k - k0];
            }
            for (std::uint32_t j = s; j < e; ++j) {
                const std::uint32_t i = scratch_[j];
                perm[s + local[keys[i] - k0]++] = i;
            }
        }
    }
    return kept;
}

}  // namespace surge::solver
