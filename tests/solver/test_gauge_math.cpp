// Free-surface elevation by the kernel sum (MeasureTool semantics) on lattices of water.
#include "surge/solver/gauges/gauge_math.hpp"

#include <gtest/gtest.h>

#include <cmath>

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
