// Free-surface elevation by the kernel sum (MeasureTool semantics) on lattices of water.
#include "surge/solver/gauges/gauge_math.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

using namespace surge::solver;

namespace {
struct Water {
    std::vector<double> pos;
    std::vector<float> rho;
    FluidCloud cloud(double dp, int dim) const {
        FluidCloud c;
        c.pos = pos.data();
        c.rho = rho.data();
        c.count = rho.size();
        c.mass = 1000.0 * std::pow(dp, dim);
        return c;
    }
};

// Water on a lattice of spacing dp with its top layer at z_top, x in [0, 0.2], y in [0, 0.1].
Water lattice(double dp, int dim, double z_top) {
    Water w;
    const int nz = static_cast<int>(std::lround(z_top / dp));
    const int nx = static_cast<int>(std::lround(0.2 / dp));
    const int ny = dim == 2 ? 0 : static_cast<int>(std::lround(0.1 / dp));
    for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j)
            for (int i = 0; i <= nx; ++i) {
                w.pos.insert(w.pos.end(), {i * dp, j * dp, k * dp});
                w.rho.push_back(1000.f);
            }
    return w;
}

double elevation(const Water& w, double dp, int dim, double x = 0.1, double y = 0.05) {
    GaugeKernel k{2, dim, 1.2 * std::sqrt(double(dim)) * dp};
    const FluidCloud c = w.cloud(dp, dim);
    const auto near = near_vertical_line(c, k, x, y);
    auto e = free_surface_elevation(c, near, k, x, y, -0.01, 0.2, dp / 4);
    EXPECT_TRUE(e.has_value());
    return e.value_or(-1);
}
}  // namespace

TEST(GaugeMath, ThreeDSurfaceSitsHalfASpacingAboveTheTopLayer) {
    // In 3-D the kernel sum of a half-space is 1/2 on its plane; the lattice's plane is
    // dp/2 above the top layer (each particle stands for a dp cube). Lattice quadrature of
    // the Wendland kernel at h/dp = 2.08 is exact to well under 1 %, which moves the 0.5
    // crossing by under 0.1 dp (dS/dz ~ 1/(2.5 h)).
    const double dp = 0.005, top = 0.05;
    const double e = elevation(lattice(dp, 3, top), dp, 3);
    EXPECT_NEAR(e, top + dp / 2, 0.1 * dp);
}

TEST(GaugeMath, TwoDThresholdSitsSlightlyAboveTheHalfSpacePlane) {
    // In 2-D MeasureTool uses 0.4 < 1/2: the crossing lies above the plane, by less than
    // h/2 (S falls from 0.5 to 0 over 2h, steepest near the plane).
    const double dp = 0.005, top = 0.05;
    const double h = 1.2 * std::sqrt(2.0) * dp;
    const double e = elevation(lattice(dp, 2, top), dp, 2);
    EXPECT_GT(e, top + dp / 2);
    EXPECT_LT(e, top + dp / 2 + 0.5 * h);
}

TEST(GaugeMath, RaisingTheWaterByOneSpacingRaisesTheGaugeByOneSpacing) {
    for (int dim : {2, 3}) {
        const double dp = 0.005;
        const double e1 = elevation(lattice(dp, dim, 0.05), dp, dim);
        const double e2 = elevation(lattice(dp, dim, 0.05 + dp), dp, dim);
        // Linear interpolation between samples dp/4 apart of a smooth S: error << dp/20.
        EXPECT_NEAR(e2 - e1, dp, 0.05 * dp) << dim << "-D";
    }
}

TEST(GaugeMath, NoWaterIsEmptyNotANumber) {
    const double dp = 0.005;
    Water w = lattice(dp, 3, 0.05);
    GaugeKernel k{2, 3, 1.2 * std::sqrt(3.0) * dp};
    const FluidCloud c = w.cloud(dp, 3);
    // A line far from the water sees nothing.
    const auto near = near_vertical_line(c, k, 1.0, 0.05);
    EXPECT_TRUE(near.empty());
    EXPECT_FALSE(free_surface_elevation(c, near, k, 1.0, 0.05, 0, 0.2, dp / 4).has_value());
    EXPECT_FALSE(shepard_interpolate(c, w.rho.data(), 1, k, 1.0, 0.05, 0.02).has_value());
}

TEST(GaugeMath, ShepardReproducesAConstantField) {
    const double dp = 0.005;
    Water w = lattice(dp, 3, 0.05);
    std::vector<float> vel(3 * w.rho.size());
    for (std::size_t i = 0; i < w.rho.size(); ++i) {
        vel[3 * i] = 0.25f;
        vel[3 * i + 2] = -0.5f;
    }
    GaugeKernel k{2, 3, 1.2 * std::sqrt(3.0) * dp};
    auto v = shepard_interpolate(w.cloud(dp, 3), vel.data(), 3, k, 0.1, 0.05, 0.048);
    ASSERT_TRUE(v.has_value());
    EXPECT_NEAR((*v)[0], 0.25, 1e-6);
    EXPECT_NEAR((*v)[1], 0.0, 1e-12);
    EXPECT_NEAR((*v)[2], -0.5, 1e-6);
}

// ---- swl gauges along any line (DualSPHysics 5.4 JGaugeSwl semantics) -----------------
namespace {
const surge::Vec3 kNoWhere(1e9, 1e9, 1e9);

surge::Vec3 swl(const Water& w, double dp, int dim, const surge::Vec3& p0, const surge::Vec3& p2,
                double pointdp) {
    GaugeKernel k{2, dim, 1.2 * std::sqrt(double(dim)) * dp};
    const FluidCloud c = w.cloud(dp, dim);
    return swl_point(c, near_segment(c, k, p0, p2), k, p0, p2, pointdp, surface_threshold(dim));
}

// Appends a copy of b shifted by dx.
Water with_copy(Water a, const Water& b, double dx) {
    for (std::size_t i = 0; i < b.rho.size(); ++i) {
        a.pos.insert(a.pos.end(), {b.pos[3 * i] + dx, b.pos[3 * i + 1], b.pos[3 * i + 2]});
        a.rho.push_back(b.rho[i]);
    }
    return a;
}
}  // namespace

TEST(GaugeMath, SwlStepsLandOnPoint2AsDualSphysicsSamples) {
    // n = floor(L / pointdp), one more when the rest is at least pointdp / 10, at least 1.
    EXPECT_EQ(swl_steps(1.0, 0.3), 4);    // rest 0.1 >= 0.03
    EXPECT_EQ(swl_steps(1.0, 0.33), 3);   // rest 0.01 < 0.033
    EXPECT_EQ(swl_steps(1.0, 2.0), 1);
    EXPECT_EQ(swl_steps(0.0, 0.1), 0);    // a single point
}

TEST(GaugeMath, HorizontalSwlFindsTheSideFaceOfTheWater) {
    // Water x in [0, 0.2] (lattice planes at -dp/2 and 0.2 + dp/2), top layer 0.05. A
    // horizontal line at z = 0.03 from x = -0.1 (dry: a wall or outside the domain) to
    // x = 0.5. The side face is a half-space plane like the top one, so in 3-D the 0.5
    // crossing lies on it within 0.1 dp (the argument of ThreeDSurfaceSits...); the line's
    // own y and z are kept exactly. Seen from the other end the line finds the other face.
    const double dp = 0.005;
    const Water w = lattice(dp, 3, 0.05);
    const surge::Vec3 a(-0.1, 0.05, 0.03), b(0.5, 0.05, 0.03);
    const surge::Vec3 f = swl(w, dp, 3, a, b, dp / 2);
    std::cout << "3-D side face: x = " << f.x() << " m, plane " << 0.2 + dp / 2 << " m\n";
    EXPECT_NEAR(f.x(), 0.2 + dp / 2, 0.1 * dp);
    EXPECT_NEAR(f.y(), 0.05, 1e-12);
    EXPECT_NEAR(f.z(), 0.03, 1e-12);
    const surge::Vec3 back = swl(w, dp, 3, b, a, dp / 2);
    EXPECT_NEAR(back.x(), -dp / 2, 0.1 * dp);
    // 2-D: threshold 0.4 < 1/2, the crossing lies beyond the plane by less than h/2.
    const Water w2 = lattice(dp, 2, 0.05);
    const double h2 = 1.2 * std::sqrt(2.0) * dp;
    const surge::Vec3 f2 = swl(w2, dp, 2, surge::Vec3(-0.1, 0, 0.03), surge::Vec3(0.5, 0, 0.03), dp / 2);
    EXPECT_GT(f2.x(), 0.2 + dp / 2);
    EXPECT_LT(f2.x(), 0.2 + dp / 2 + 0.5 * h2);
}

TEST(GaugeMath, VerticalSwlStartingBelowTheBedGivesTheSurface) {
    // From z = -0.1 (below the water, where a bed would be) to 0.2: the same surface as
    // MeasureTool's elevation, which sits on the top plane within 0.1 dp in 3-D.
    const double dp = 0.005, top = 0.05;
    const Water w = lattice(dp, 3, top);
    const surge::Vec3 s = swl(w, dp, 3, surge::Vec3(0.1, 0.05, -0.1), surge::Vec3(0.1, 0.05, 0.2), dp / 4);
    EXPECT_NEAR(s.z(), top + dp / 2, 0.1 * dp);
    EXPECT_NEAR(s.x(), 0.1, 1e-12);
    // Both interpolate the same smooth S linearly between samples dp/4 apart.
    EXPECT_NEAR(s.z(), elevation(w, dp, 3), 0.02 * dp);
}

TEST(GaugeMath, SwlIsTheFirstChangeFromWaterToEmptyNotTheFarthestWater) {
    // Two blocks with a gap: DualSPHysics stops at the first water-to-empty change, the
    // front of the first block, not at the far block (a detached splash, say).
    const double dp = 0.005;
    const Water one = lattice(dp, 3, 0.05);
    const Water two = with_copy(one, one, 0.4);
    const surge::Vec3 f = swl(two, dp, 3, surge::Vec3(-0.1, 0.05, 0.03), surge::Vec3(0.9, 0.05, 0.03), dp / 2);
    EXPECT_NEAR(f.x(), 0.2 + dp / 2, 0.1 * dp);
}

TEST(GaugeMath, SwlWithNoWaterGivesPoint0AndAllWaterGivesPoint2) {
    // DualSPHysics' values: no sample wet -> point0; wet up to the last sample -> point2.
    const double dp = 0.005;
    const Water w = lattice(dp, 3, 0.05);
    const surge::Vec3 a(1.0, 0.05, 0.0), b(1.0, 0.05, 0.2);
    const surge::Vec3 none = swl(w, dp, 3, a, b, dp / 2);
    EXPECT_EQ(none.x(), a.x());
    EXPECT_EQ(none.y(), a.y());
    EXPECT_EQ(none.z(), a.z());
    const surge::Vec3 c(0.05, 0.05, 0.02), d(0.15, 0.05, 0.02);
    const surge::Vec3 all = swl(w, dp, 3, c, d, dp / 2);
    EXPECT_NEAR((all - d).norm(), 0.0, 1e-12);
    // A line that never reaches the case (e.g. wholly outside the domain): point0 too.
    const surge::Vec3 far = swl(w, dp, 3, kNoWhere, kNoWhere + surge::Vec3(0, 0, 1), 0.1);
    EXPECT_EQ(far.z(), kNoWhere.z());
}

// maxz (DualSPHysics' gauge): the highest fluid particle within distlimit of the vertical
// through point0, between point0.z and point0.z + height; point0.z when there is none.
TEST(GaugeMath, MaxZIsTheHighestParticleNearTheVertical) {
    Water w = lattice(0.01, 3, 0.1);            // top layer at z = 0.1
    w.pos.insert(w.pos.end(), {0.104, 0.05, 0.3});   // a drop 4 mm from the vertical at x = 0.1
    w.rho.push_back(1000.f);
    w.pos.insert(w.pos.end(), {0.1, 0.08, 0.5});      // 30 mm away in y
    w.rho.push_back(1000.f);
    const FluidCloud c = w.cloud(0.01, 3);
    const surge::Vec3 bottom(0.1, 0.05, 0.0);
    EXPECT_DOUBLE_EQ(max_fluid_z(c, 3, bottom, 1.0, 0.005), 0.3);
    EXPECT_DOUBLE_EQ(max_fluid_z(c, 3, bottom, 1.0, 0.04), 0.5);
    EXPECT_DOUBLE_EQ(max_fluid_z(c, 3, bottom, 0.25, 0.005), 0.1);   // the drop is above the top
    // In 2-D y is not a distance: the particle 30 mm away in y is on the vertical.
    EXPECT_DOUBLE_EQ(max_fluid_z(c, 2, bottom, 1.0, 0.005), 0.5);
    // Nothing within the radius: point0's z.
    EXPECT_DOUBLE_EQ(max_fluid_z(c, 3, surge::Vec3(0.5, 0.05, 0.02), 1.0, 0.005), 0.02);
}
