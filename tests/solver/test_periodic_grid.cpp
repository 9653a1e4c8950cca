// Neighbour search on periodic grids against brute force with the minimum-image
// distance (2-D periodic in x; 3-D periodic in x and z, and in all three axes; with
// increments, DualSPHysics' XPeriodicIncZ ..., the nearest image over the sheared
// lattice), at the sort positions and after a move past the edges as in the symplectic
// corrector; every neighbour is found exactly once, through the row of its image. Also:
// wrap().
#include "surge/solver/sph/neighbour_grid.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <random>

using namespace surge::solver;

namespace {

// inc[k][m]: periodic axis k's increment along axis m (zero along periodic axes).
using Increments = double[3][3];
const Increments kNoIncrement = {};

template <int D>
void check_periodic_search(unsigned seed, const bool (&peri)[3], double move,
                           const Increments& inc = kNoIncrement) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double h = 0.037, support = 2 * h;
    // Periods that are not a whole number of cells (cells are support/2 = 0.037).
    const double ext[3] = {0.41, 0.33, 0.29};
    const std::size_t n = D == 2 ? 1500 : 3000;
    VecN<D, double> lo, hi;
    for (int k = 0; k < D; ++k) {
        lo[k] = -0.1;
        hi[k] = -0.1 + ext[k];
    }
    NeighbourGrid<D> grid;
    grid.setup(lo, hi, support);
    for (int k = 0; k < D; ++k)
        if (peri[k]) grid.make_periodic(k, inc[k]);
    std::vector<VecN<D, double>> pts(n);
    for (auto& p : pts)
        for (int k = 0; k < D; ++k) p[k] = lo[k] + u(gen) * ext[k];
    // Points on the edges themselves.
    pts[0][0] = lo[0];
    pts[1][0] = std::nextafter(hi[0], lo[0]);
    std::vector<std::uint32_t> keys(n), perm;
    for (std::size_t i = 0; i < n; ++i) keys[i] = (i % 2) * grid.ncells() + grid.cell_of(pts[i]);
    ASSERT_EQ(grid.sort(keys, perm), n);
    // Moved after the sort, possibly out of the period (wrapping waits for the next sort).
    std::vector<VecN<D, double>> at(n);
    double drift = 0;
    for (std::size_t i = 0; i < n; ++i) {
        at[i] = pts[perm[i]];
        double d2 = 0;
        for (int k = 0; k < D; ++k) {
            const double e = move * (2 * u(gen) - 1) / std::sqrt(double(D));
            at[i][k] += e;
            d2 += e * e;
        }
        drift = std::max(drift, std::sqrt(d2));
    }
    grid.set_drift(drift);
    // The nearest of b's images b + sum_k n_k T_k, n_k in {-1, 0, 1} on periodic axes,
    // T_k = ext_k e_k - inc_k.
    auto min_image_r2 = [&](const VecN<D, double>& a, const VecN<D, double>& b) {
        double best = std::numeric_limits<double>::infinity();
        const int combos = D == 2 ? 9 : 27;
        for (int c = 0; c < combos; ++c) {
            double img[D];
            for (int m = 0; m < D; ++m) img[m] = b[m];
            bool ok = true;
            for (int k = 0, rest = c; k < D; ++k, rest /= 3) {
                const int nk = rest % 3 - 1;
                if (nk == 0) continue;
                if (!peri[k]) ok = false;
                for (int m = 0; m < D; ++m) img[m] += nk * (m == k ? ext[k] : -inc[k][m]);
            }
            if (!ok) continue;
            double r2 = 0;
            for (int m = 0; m < D; ++m) r2 += (a[m] - img[m]) * (a[m] - img[m]);
            best = std::min(best, r2);
        }
        return best;
    };
    std::size_t pairs = 0, across = 0;
    for (std::size_t a = 0; a < n; ++a) {
        std::map<std::uint32_t, int> found;   // b -> times found within the support
        for (int g = 0; g < 2; ++g)
            grid.for_each_range(at[a], g, [&](std::uint32_t f, std::uint32_t l, const double* sh) {
                for (std::uint32_t b = f; b < l; ++b) {
                    double r2 = 0;
                    for (int k = 0; k < D; ++k) {
                        const double e = at[a][k] + sh[k] - at[b][k];
                        r2 += e * e;
                    }
                    if (r2 < support * support && b != a) ++found[b];
                }
            });
        std::map<std::uint32_t, int> expect;
        for (std::uint32_t b = 0; b < n; ++b) {
            if (b == a || !(min_image_r2(at[a], at[b]) < support * support)) continue;
            expect[b] = 1;
            double r2 = 0;
            for (int k = 0; k < D; ++k) r2 += (at[a][k] - at[b][k]) * (at[a][k] - at[b][k]);
            across += !(r2 < support * support);
        }
        ASSERT_EQ(found, expect) << "particle " << a;
        pairs += expect.size();
    }
    EXPECT_GT(pairs, n * (D == 2 ? 20 : 5));   // real neighbourhoods
    EXPECT_GT(across, n / 10);                 // many pairs exist only across an edge
}

}  // namespace

TEST(PeriodicGrid, MatchesMinimumImageBruteForce2DPeriodicX) {
    check_periodic_search<2>(11, {true, false, false}, 0.0);
    check_periodic_search<2>(12, {true, false, false}, 0.15 * 0.037);
}
TEST(PeriodicGrid, MatchesMinimumImageBruteForce2DPeriodicXZ) {
    check_periodic_search<2>(13, {true, true, false}, 0.15 * 0.037);
}
TEST(PeriodicGrid, MatchesMinimumImageBruteForce3DPeriodicXZ) {
    check_periodic_search<3>(14, {true, false, true}, 0.0);
    check_periodic_search<3>(15, {true, false, true}, 0.15 * 0.037);
}
TEST(PeriodicGrid, MatchesMinimumImageBruteForce3DPeriodicXYZ) {
    check_periodic_search<3>(16, {true, true, true}, 0.15 * 0.037);
}

// An inclined channel's seam: periodic in x, moved along z (2-D; 3-D also along y), the
// increment several supports long so that an image without it would find other points.
TEST(PeriodicGrid, MatchesNearestImageBruteForceWithIncrements2D) {
    const Increments inc = {{0, 0.19, 0}};   // solver axes of 2-D: x, z
    check_periodic_search<2>(21, {true, false, false}, 0.0, inc);
    check_periodic_search<2>(22, {true, false, false}, 0.15 * 0.037, inc);
    const Increments down = {{0, -0.05, 0}};
    check_periodic_search<2>(23, {true, false, false}, 0.15 * 0.037, down);
}
TEST(PeriodicGrid, MatchesNearestImageBruteForceWithIncrements3D) {
    const Increments inc = {{0, 0.07, -0.12}};
    check_periodic_search<3>(24, {true, false, false}, 0.15 * 0.037, inc);
    // Periodic in x and y, each moving along z.
    const Increments both = {{0, 0, 0.09}, {0, 0, -0.04}};
    check_periodic_search<3>(25, {true, true, false}, 0.15 * 0.037, both);
}
TEST(PeriodicGrid, IncrementAlongAPeriodicAxisIsRefused) {
    NeighbourGrid<3> grid;
    VecN<3, double> lo, hi;
    for (int k = 0; k < 3; ++k) lo[k] = 0, hi[k] = 1;
    grid.setup(lo, hi, 0.1);
    grid.make_periodic(2);
    const double inc[3] = {0, 0, 0.3};
    EXPECT_THROW(grid.make_periodic(0, inc), std::invalid_argument);
}

TEST(PeriodicGrid, WrapMovesAPointByTheIncrementsOfThePeriodsItCrossed) {
    NeighbourGrid<2> grid;
    VecN<2, double> lo, hi;
    lo[0] = 1.0, lo[1] = 0;
    hi[0] = 1.5, hi[1] = 1;
    grid.setup(lo, hi, 0.1);
    const double inc[2] = {0, 0.25};
    grid.make_periodic(0, inc);
    double inside[2] = {1.2, 0.4};
    grid.wrap(inside);
    EXPECT_EQ(inside[0], 1.2);
    EXPECT_EQ(inside[1], 0.4);
    double up[2] = {1.55, 0.4};   // left through the upper edge: back at the lower one, z + 0.25
    grid.wrap(up);
    EXPECT_NEAR(up[0], 1.05, 1e-15);
    EXPECT_NEAR(up[1], 0.65, 1e-15);
    double down[2] = {-0.3, 0.4};   // three periods below: z - 3 x 0.25
    grid.wrap(down);
    EXPECT_NEAR(down[0], 1.2, 1e-15);
    EXPECT_NEAR(down[1], -0.35, 1e-15);
    double edge[2] = {1.5, 0.0};   // the upper edge belongs to the next period
    grid.wrap(edge);
    EXPECT_EQ(edge[0], 1.0);
    EXPECT_EQ(edge[1], 0.25);
}

TEST(PeriodicGrid, WrapBringsPositionsIntoThePeriod) {
    NeighbourGrid<2> grid;
    VecN<2, double> lo, hi;
    lo[0] = 1.0, lo[1] = 0;
    hi[0] = 1.5, hi[1] = 1;
    grid.setup(lo, hi, 0.1);
    grid.make_periodic(0);
    EXPECT_DOUBLE_EQ(grid.period(0), 0.5);
    EXPECT_EQ(grid.wrap(1.2, 0), 1.2);          // inside: unchanged, bit for bit
    EXPECT_NEAR(grid.wrap(1.55, 0), 1.05, 1e-15);
    EXPECT_NEAR(grid.wrap(0.9, 0), 1.4, 1e-15);
    EXPECT_NEAR(grid.wrap(-1.3, 0), 1.2, 1e-15);   // several periods away
    EXPECT_EQ(grid.wrap(1.5, 0), 1.0);          // the upper edge belongs to the next period
    const double w = grid.wrap(std::nextafter(1.0, 0.0), 0);
    EXPECT_GE(w, 1.0);
    EXPECT_LT(w, 1.5);
    // A period shorter than 2.5 supports would find a neighbour twice: refused.
    NeighbourGrid<2> small;
    hi[0] = 1.2;
    small.setup(lo, hi, 0.1);
    EXPECT_THROW(small.make_periodic(0), std::invalid_argument);
    // A search that ignores the row shifts is refused on a periodic grid.
    VecN<2, double> p;
    p[0] = 1.0, p[1] = 0.5;
    EXPECT_THROW(grid.for_each_range(p, 1, [](std::uint32_t, std::uint32_t) {}), std::logic_error);
}
