// Water pressure where a floating body meets a wall (wall_pressure.hpp).
//
// A body (6 particles across) sits on a wall of 5 particle layers inside a lattice with the
// linear pressure p(r) = ρ0 g (Zs − z) + G x on every particle (fluid, wall and body, as an
// exact mDBC would give), all at rest with ρ = ρ0. Theory for the symmetric pair sum
// F = −Σ_k Σ_j V² (p_k + p_j)/... ∇W_kj over a full lattice around the body: the body–body
// pairs cancel (antisymmetric), Σ_j ∇W_kj = 0 on a symmetric lattice, and the rest is
// F = −∇p · V_body · m, where m = −Σ_j V (x_j − x_k) ∂_x W_kj is the lattice's first moment
// (1 in the continuum). So:
//  - with fluid where the wall is ("immersed"), F = −∇p V m to float rounding;
//  - resting on the wall with the wall pressure, the fit of a linear field is exact and the
//    wall acts as that fluid: the same F to float rounding (1e-4 relative allows for the
//    float sums over ~10^3 pairs in a different order);
//  - resting without it (DualSPHysics with Chrono), the bottom face gets no pressure and the
//    vertical force is below half of Archimedes (here it even points down).
#include "surge/solver/bodies/floating_force.hpp"
#include "surge/solver/schemes/registry.hpp"
#include "surge/solver/sph/kernels.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace surge::solver;
using surge::ParticleType;

namespace {

template <int D>
struct Lattice {
    double dp = 0.01, rho0 = 1000, g = 9.81, zs = 0, grad_x = 0;
    Physics<D> ph;
    NeighbourGrid<D> grid;
    std::vector<VecN<D, double>> pos;
    std::vector<VecN<D, float>> vel;
    std::vector<float> rho, press;
    std::vector<std::uint32_t> cell;
    std::vector<ParticleType> type;
    std::vector<std::vector<double>> xs;
    std::vector<std::vector<float>> vs;
    std::vector<int> body;   // per boundary particle
    std::size_t nb = 0;

    double pressure(const VecN<D, double>& r) const { return rho0 * g * (zs - r[D - 1]) + grad_x * r[0]; }

    // wall: "fluid", "fixed" or "none" for the layers below z = 0. water above them: "all"
    // (the lattice), "none", or "tip": two columns three particles high against the body's
    // face at x = −3 dp, as the swash tip that first reaches a boulder on a dry bed.
    Lattice(const std::string& wall, const std::string& water) {
        const double h = 1.2 * std::sqrt(double(D)) * dp;
        ph.h = float(h);
        ph.support2 = float(4 * h * h);
        ph.eta2 = float(0.01 * h * h);
        ph.rho0 = float(rho0);
        ph.mass_fluid = ph.mass_bound = float(rho0 * std::pow(dp, D));
        ph.visco = 0;
        zs = 14 * dp;
        grad_x = 0.3 * rho0 * g;
        const int nx = 10, nz = 14, layers = 5, ny = D == 3 ? 16 : 1;
        struct P {
            VecN<D, double> r;
            ParticleType t;
        };
        std::vector<P> all;
        for (int i = -nx; i < nx; ++i)
            for (int l = 0; l < ny; ++l)
                for (int j = -layers; j < nz; ++j) {
                    VecN<D, double> r;
                    r[0] = (i + 0.5) * dp;
                    if constexpr (D == 3) r[1] = (l - ny / 2 + 0.5) * dp;
                    r[D - 1] = (j + 0.5) * dp;
                    bool in_body = std::fabs(r[0]) < 3 * dp && r[D - 1] > 0 && r[D - 1] < 6 * dp;
                    if constexpr (D == 3) in_body = in_body && std::fabs(r[1]) < 3 * dp;
                    ParticleType t = ParticleType::Fluid;
                    if (in_body) t = ParticleType::Floating;
                    else if (j < 0) {
                        if (wall == "none") continue;
                        if (wall == "fixed") t = ParticleType::Fixed;
                    } else if (water == "none") {
                        continue;
                    } else if (water == "tip" && !(r[0] > -5 * dp && r[0] < -3 * dp && r[D - 1] < 3 * dp)) {
                        continue;
                    }
                    all.push_back({r, t});
                }
        VecN<D, double> lo, hi;
        for (int k = 0; k < D; ++k) {
            lo[k] = -0.2;
            hi[k] = 0.2;
        }
        grid.setup(lo, hi, 2 * h);
        std::vector<std::uint32_t> keys(all.size()), perm;
        for (std::size_t i = 0; i < all.size(); ++i)
            keys[i] = (all[i].t == ParticleType::Fluid ? grid.ncells() : 0) + grid.cell_of(all[i].r);
        grid.sort(keys, perm);
        xs.assign(D, std::vector<double>(all.size() + kPad, 1e9));
        vs.assign(D, std::vector<float>(all.size() + kPad, 0.f));
        for (std::uint32_t i : perm) {
            const P& p = all[i];
            pos.push_back(p.r);
            vel.push_back(VecN<D, float>::zero());
            rho.push_back(float(rho0));
            press.push_back(float(pressure(p.r)));
            cell.push_back(grid.cell_of(p.r));
            type.push_back(p.t);
            for (int k = 0; k < D; ++k) xs[std::size_t(k)][pos.size() - 1] = p.r[k];
            if (p.t != ParticleType::Fluid) {
                ++nb;
                body.push_back(p.t == ParticleType::Floating ? 0 : -1);
            }
        }
        rho.resize(rho.size() + kPad, 1.f);     // padding read by the pair loop's lanes
        press.resize(press.size() + kPad, 0.f);
    }
    ParticleView<D> view() const {
        ParticleView<D> pv{};
        pv.rho = rho.data();
        pv.press = press.data();
        for (int k = 0; k < D; ++k) {
            pv.x[k] = xs[std::size_t(k)].data();
            pv.v[k] = vs[std::size_t(k)].data();
        }
        return pv;
    }
    // Σ_k m_k a_k over the body, optionally with the wall pressure.
    VecN<D, double> body_force(bool wall_pressure) const {
        const WendlandKernel<D> kern(ph.h);
        const ParticleView<D> pv = view();
        using Scheme = WcsphScheme<ArtificialViscosity, NoDensityDiffusion>;
        using Terms = Scheme::WallForceTerms;
        const Terms::Params params = Scheme::wall_force_params(ph);
        std::vector<VecN<D, float>> acc(nb, VecN<D, float>::zero());
        for (std::size_t i = 0; i < nb; ++i)
            if (body[i] == 0)
                acc[i] = wall_particle_acceleration<D, WendlandKernel<D>, Terms>(
                    kern, ph, params, grid, pv, std::uint32_t(i));
        if (wall_pressure) {
            std::vector<VecN<D, double>> rc(1, VecN<D, double>::zero());
            rc[0][D - 1] = 3 * dp;
            BodyParticles bp;
            for (std::size_t i = 0; i < nb; ++i)
                if (body[i] >= 0) bp.index.push_back(std::uint32_t(i)), bp.body.push_back(body[i]);
            add_wall_pressures<D>(kern, ph, grid, pv, type.data(), bp, rc, acc);
        }
        VecN<D, double> f = VecN<D, double>::zero();
        for (std::size_t i = 0; i < nb; ++i)
            if (body[i] == 0)
                for (int k = 0; k < D; ++k) f[k] += ph.mass_bound * double(acc[i][k]);
        return f;
    }
    // m = −Σ_j V (x_j − x_k) ∂_x W_kj on the full lattice (first moment, 1 in the continuum).
    double lattice_moment() const {
        const WendlandKernel<D> kern(ph.h);
        const double v = std::pow(dp, D);
        double m = 0;
        const int n = 6;
        for (int i = -n; i <= n; ++i)
            for (int l = (D == 3 ? -n : 0); l <= (D == 3 ? n : 0); ++l)
                for (int j = -n; j <= n; ++j) {
                    const double dx = i * dp, dy = l * dp, dz = j * dp;
                    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
                    if (r == 0 || r >= 2 * ph.h) continue;
                    // ∇_k W_kj = F (r_k − r_j) = −F (dx, dy, dz) for r_j − r_k = (dx, dy, dz).
                    m -= v * dx * dx * double(kern.fac(float(r)));
                }
        return m;
    }
};

template <int D>
void check_resting_body() {
    const Lattice<D> immersed("fluid", "all"), resting("fixed", "all");
    const double vol = std::pow(6 * immersed.dp, D);
    const double m = immersed.lattice_moment();
    const VecN<D, double> fa = immersed.body_force(false);
    // F = −∇p V m: ∂p/∂x = G, ∂p/∂z = −ρ0 g.
    const double fz = immersed.rho0 * immersed.g * vol * m, fx = -immersed.grad_x * vol * m;
    EXPECT_NEAR(fa[D - 1], fz, 1e-4 * fz) << "immersed, lattice moment " << m;
    EXPECT_NEAR(fa[0], fx, 1e-4 * fz);
    const VecN<D, double> fb = resting.body_force(true);
    for (int k = 0; k < D; ++k) EXPECT_NEAR(fb[k], fa[k], 1e-4 * fz) << "axis " << k;
    const VecN<D, double> fc = resting.body_force(false);
    EXPECT_LT(fc[D - 1], 0.5 * fz);
}

}  // namespace

TEST(WallPressure, RestingBodyGetsTheImmersedForce2D) { check_resting_body<2>(); }
TEST(WallPressure, RestingBodyGetsTheImmersedForce3D) { check_resting_body<3>(); }

TEST(WallPressure, NoFluidNoWallPressure) {
    const Lattice<2> dry("fixed", "none");
    const VecN<2, double> f = dry.body_force(true);
    EXPECT_EQ(f[0], 0.0);
    EXPECT_EQ(f[1], 0.0);
}

// The swash tip on a boulder resting on a dry bed (docs/campaign.md, "B111 at 1.025"): six
// fluid particles against one face, at an impact-like pressure that rises towards the face and
// the bed (up to p_max). Whatever water gets under the base comes from them, so it cannot
// press harder than p_max anywhere under it: the wall term's upward force is at most p_max
// times the base's length (per unit width). Before air counted among the fit's samples, the
// fit of the six alone, extrapolated under the base, gave 166.6 N/m, 2.8 times that bound.
TEST(WallPressure, SwashTipOnADryBedPressesTheBaseAtMostAtItsOwnPressure) {
    Lattice<2> tip("fixed", "tip");
    const double dp = tip.dp;
    tip.zs = 3 * dp;
    tip.grad_x = 5.0e4;   // Pa/m: 0.5 kPa per dp towards the face, besides 98 Pa per dp downwards
    VecN<2, double> far;   // the tip's far upper corner, where the pressure is zero
    far[0] = -5 * dp;
    far[1] = 3 * dp;
    double p_max = 0;
    for (std::size_t i = 0; i < tip.type.size(); ++i)
        if (tip.type[i] == ParticleType::Fluid) {
            tip.press[i] = float(tip.pressure(tip.pos[i]) - tip.pressure(far));
            p_max = std::max(p_max, double(tip.press[i]));
        }
    ASSERT_GT(p_max, 500.0);
    const double wall_z = tip.body_force(true)[1] - tip.body_force(false)[1];
    EXPECT_GT(wall_z, 0.0) << "the wet corner still presses up";
    EXPECT_LT(wall_z, p_max * 6 * dp) << "p_max " << p_max << " Pa";
}

// Fluid only in one horizontal row around the body: the fit cannot see a vertical gradient,
// so the wall pressure is the samples' mean (no extrapolation from a degenerate fit).
TEST(WallPressure, DegenerateSamplesGiveTheirMean) {
    PressureMoments<2> s;
    s.wet = true;
    for (double x : {-1.0, 0.0, 1.0, 2.0}) {
        Eigen::Vector3d phi(1, x, 0.5);
        s.m += phi * phi.transpose();
        s.rhs += (100 + 10 * x) * phi;
    }
    const WallPressureField<2> f = fit_wall_pressure<2>(s, VecN<2, double>::zero(), 1.0);
    ASSERT_TRUE(f.valid);
    EXPECT_DOUBLE_EQ(f.a0, 105.0);
    EXPECT_EQ(f.grad[0], 0.0);
    EXPECT_EQ(f.grad[1], 0.0);
}
