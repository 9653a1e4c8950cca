// Water pressure on a floating body where it meets a wall (docs/decisions.md, "A body
// resting on a wall keeps its buoyancy"; parameter FtWallPressure).
//
// The fluid force of floating_force.hpp sums over FLUID neighbours only. A body resting on
// the bed has boundary particles, not fluid, under its bottom face, so nothing presses it
// up while the water above presses it down: a boulder resting in still water got 6 % of
// its buoyancy (docs/floating.md). A laboratory boulder on a bed has water under it (the
// contact of two hard, rough faces is not watertight) at the pressure of the water around.
// Model: the wall particles w within 2h of a body act on it as fluid would, at the pressure
//
//   p_wall(r) = max(0, a0 + a·(r − r_c)),
//   (a0, a) = argmin Σ_k Σ_b W_kb [p_b − a0 − a·(r_b − r_c)]²   (k body, b fluid particles)
//
// the weighted linear least-squares fit of the pressure of the fluid around the body
// (hydrostatic plus the wave's mean gradient: the Froude–Krylov part of the load), and
//
//   a_k += −Σ_w m_w [p_wall(r_k) + p_wall(r_w)]/ρ0² ∇_k W_kw          (pressure only)
//
// the pressure term of the fluid sum with ρ = ρ0 (the wall particle's volume dp^D). No
// viscosity: tangential wall forces are ODE's friction. Why this adds no double count: for a
// uniform p on both sides of a plane face, the symmetric pair sum over a half-space of
// neighbours gives exactly p per unit area, whether that half-space is fluid, wall, or a
// water gap over a wall; the wall term only fills the part of the kernel the fluid leaves
// empty. Without fluid around the body (no samples) there is no wall pressure. When the
// samples do not span every direction (|smallest eigenvalue| of the scaled normal matrix
// < 1e-3 of the largest), the gradient is not fitted: p_wall is their weighted mean.
//
// Air is a sample too. Where no particle fills a body particle's kernel (a free surface, a
// dry face), that empty part, Σ_e = 1 − Σ_j V_j W_kj, enters the fit as air at p = 0 with the
// weight Σ_e / V at the centroid of the empty part, r_k − Σ_j V_j W_kj (r_j − r_k) / Σ_e (the
// full kernel's first moment is zero). Without it a swash tip of a few particles on one face
// of a boulder on a dry bed was fitted alone and its pressure extrapolated under the whole
// base: 34–49 kPa from samples of at most 5.3 kPa, 50 times the boulder's weight upward
// (docs/campaign.md, "B111 at 1.025"). Only an empty part above kAirShare counts: a lattice
// fills the kernel to within about 1 %, a flat free surface leaves half of it empty, so a
// submerged body has no air samples and its fit (and its exact hydrostatic force) is as before.
//
// Determinism: the per-particle moment sums and accelerations are computed in parallel, one
// particle per thread; the sums over each body are serial in particle order and in double.
#pragma once

#include "surge/solver/bodies/body_particles.hpp"
#include "surge/solver/sph/neighbour_grid.hpp"
#include "surge/solver/sph/particle_view.hpp"
#include "surge/solver/sph/physics.hpp"
#include "surge/solver/terms/pair.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <vector>

namespace surge::solver {

// The fitted field of one body: p(r) = max(0, a0 + grad·(r − origin)).
template <int D>
struct WallPressureField {
    bool valid = false;
    double a0 = 0;
    VecN<D, double> grad = VecN<D, double>::zero();
    VecN<D, double> origin = VecN<D, double>::zero();
    float at(const double* r) const {
        double p = a0;
        for (int k = 0; k < D; ++k) p += grad[k] * (r[k] - origin[k]);
        return float(std::max(0.0, p));
    }
};

// Normal equations of the fit for one body particle, φ = [1, (r_b − r_c)/h].
template <int D>
struct PressureMoments {
    Eigen::Matrix<double, D + 1, D + 1> m = Eigen::Matrix<double, D + 1, D + 1>::Zero();
    Eigen::Matrix<double, D + 1, 1> rhs = Eigen::Matrix<double, D + 1, 1>::Zero();
    bool wet = false;   // some fluid among the samples (air alone gives no wall pressure)
};

// The least empty share of a body particle's kernel that counts as air (see the top).
inline constexpr double kAirShare = 0.05;

template <int D, class Kernel>
PressureMoments<D> fluid_pressure_moments(const Kernel& kern, const Physics<D>& ph,
                                          const NeighbourGrid<D>& grid, const ParticleView<D>& pv,
                                          std::uint32_t a, const VecN<D, double>& rc) {
    PressureMoments<D> pm;
    const double inv_h = 1.0 / ph.h;
    auto add_sample = [&](const double* r, double weight, double p) {
        Eigen::Matrix<double, D + 1, 1> phi;
        phi[0] = 1;
        for (int k = 0; k < D; ++k) phi[k + 1] = (r[k] - rc[k]) * inv_h;
        pm.m.noalias() += weight * phi * phi.transpose();
        pm.rhs += weight * p * phi;
    };
    // Kernel sum and first moment of every particle around a (air: what they leave empty).
    double filled = 0, moment[D] = {};
    auto each = [&](int group, double volume, bool sample) {
        grid.for_each_range(pv.pos(a), group, [&](std::uint32_t f, std::uint32_t l) {
            for (std::uint32_t b = f; b < l; ++b) {
                double d[D], r2 = 0;
                for (int k = 0; k < D; ++k) {
                    d[k] = pv.x[k][b] - pv.x[k][a];
                    r2 += d[k] * d[k];
                }
                if (r2 >= ph.support2) continue;
                const double w = kern.w(float(std::sqrt(r2)));
                filled += volume * w;
                for (int k = 0; k < D; ++k) moment[k] += volume * w * d[k];
                if (sample) {
                    pm.wet = true;
                    double rb[D];
                    for (int k = 0; k < D; ++k) rb[k] = pv.x[k][b];
                    add_sample(rb, w, double(pv.press[b]));
                }
            }
        });
    };
    const double v_fluid = double(ph.mass_fluid) / ph.rho0, v_bound = double(ph.mass_bound) / ph.rho0;
    each(FluidNeighbours::group, v_fluid, true);
    each(BoundaryNeighbours::group, v_bound, false);
    const double empty = 1 - filled;
    if (empty > kAirShare) {
        double r_air[D];
        for (int k = 0; k < D; ++k) r_air[k] = pv.x[k][a] - moment[k] / empty;
        add_sample(r_air, empty / v_fluid, 0.0);
    }
    return pm;
}

template <int D>
WallPressureField<D> fit_wall_pressure(const PressureMoments<D>& s, const VecN<D, double>& rc, double h) {
    WallPressureField<D> f;
    f.origin = rc;
    if (!s.wet || !(s.m(0, 0) > 0)) return f;   // no fluid around the body
    f.valid = true;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, D + 1, D + 1>> es(s.m / s.m(0, 0));
    const auto& ev = es.eigenvalues();
    if (ev[0] < 1e-3 * ev[D]) {
        f.a0 = s.rhs[0] / s.m(0, 0);
        return f;
    }
    const Eigen::Matrix<double, D + 1, 1> a = s.m.ldlt().solve(s.rhs);
    f.a0 = a[0];
    for (int k = 0; k < D; ++k) f.grad[k] = a[k + 1] / h;
    return f;
}

// Adds the wall-pressure term to acc[a] for body particle a (type Floating) with field f.
template <int D, class Kernel>
void add_wall_pressure(const Kernel& kern, const Physics<D>& ph, const NeighbourGrid<D>& grid,
                       const ParticleView<D>& pv, const ParticleType* type, std::uint32_t a,
                       const WallPressureField<D>& f, VecN<D, float>& acc) {
    double ra[D];
    for (int k = 0; k < D; ++k) ra[k] = pv.x[k][a];
    const float pa = f.at(ra);
    const float coef0 = ph.mass_bound / (ph.rho0 * ph.rho0);
    grid.for_each_range(ra, BoundaryNeighbours::group, [&](std::uint32_t first, std::uint32_t last) {
        for (std::uint32_t w = first; w < last; ++w) {
            if (type[w] == ParticleType::Floating) continue;   // bodies meet bodies through ODE
            float dx[D];
            float r2 = 0;
            double rw[D];
            for (int k = 0; k < D; ++k) {
                rw[k] = pv.x[k][w];
                dx[k] = float(ra[k] - rw[k]);
                r2 += dx[k] * dx[k];
            }
            if (r2 >= ph.support2 || r2 < 1e-18f) continue;
            const float mcf = coef0 * (pa + f.at(rw)) * kern.fac_inside(std::sqrt(r2));
            for (int k = 0; k < D; ++k) acc[k] -= mcf * dx[k];
        }
    });
}

// The wall-pressure term of every body added to its particles' acc. bp: the body particles
// in index order with their bodies (body_particles.hpp); rc: each body's centre.
template <int D, class Kernel>
void add_wall_pressures(const Kernel& kern, const Physics<D>& ph, const NeighbourGrid<D>& grid,
                        const ParticleView<D>& pv, const ParticleType* type, const BodyParticles& bp,
                        const std::vector<VecN<D, double>>& rc, std::vector<VecN<D, float>>& acc) {
    const std::size_t n = bp.index.size();
    std::vector<PressureMoments<D>> mom(n);
#pragma omp parallel for schedule(dynamic, 64)
    for (std::size_t j = 0; j < n; ++j)
        mom[j] = fluid_pressure_moments<D>(kern, ph, grid, pv, bp.index[j], rc[std::size_t(bp.body[j])]);
    std::vector<PressureMoments<D>> sum(rc.size());
    for (std::size_t j = 0; j < n; ++j) {   // serial, particle order: deterministic
        PressureMoments<D>& s = sum[std::size_t(bp.body[j])];
        s.m += mom[j].m;
        s.rhs += mom[j].rhs;
        s.wet = s.wet || mom[j].wet;
    }
    std::vector<WallPressureField<D>> field(rc.size());
    for (std::size_t b = 0; b < rc.size(); ++b) field[b] = fit_wall_pressure<D>(sum[b], rc[b], ph.h);
#pragma omp parallel for schedule(dynamic, 64)
    for (std::size_t j = 0; j < n; ++j) {
        const WallPressureField<D>& f = field[std::size_t(bp.body[j])];
        if (f.valid) add_wall_pressure<D>(kern, ph, grid, pv, type, bp.index[j], f, acc[bp.index[j]]);
    }
}

}  // namespace surge::solver
