// The damping-zone law (waves/damping_zone.hpp, Altomare et al. 2017 eq. 12): the quadratic
// growth from limitmin to limitmax, the overlimit band, the per-component factors, a
// zone along an oblique direction, the optional x-y polygon domain, and refused zones.
#include "surge/core/errors.hpp"
#include "surge/solver/waves/damping_zone.hpp"

#include <gtest/gtest.h>

using namespace surge;
using namespace surge::solver;

namespace {
DampingZone zone_x() {
    DampingZone z;
    z.limitmin = Vec3(1, 0, 0);
    z.limitmax = Vec3(3, 0, 0);
    z.overlimit = 0.5;
    z.redumax = 10;
    z.factorxyz = Vec3(1, 1, 0.5);
    return z;
}
}  // namespace

TEST(DampingZone, GrowsQuadraticallyToRedumaxAndStopsPastTheOverlimit) {
    const DampingZoneLaw law(zone_x());
    EXPECT_EQ(law.strength(Vec3(0.9, 0, 0)), 0.0);
    EXPECT_EQ(law.strength(Vec3(1.0, 0, 0)), 0.0);
    EXPECT_NEAR(law.strength(Vec3(2.0, 0, 0.3)), 0.25, 1e-15);   // s = 1/2
    EXPECT_NEAR(law.strength(Vec3(2.5, 7, 0)), 0.5625, 1e-15);   // s = 3/4, any y and z
    EXPECT_EQ(law.strength(Vec3(3.0, 0, 0)), 1.0);
    EXPECT_EQ(law.strength(Vec3(3.4, 0, 0)), 1.0);               // inside the overlimit
    EXPECT_EQ(law.strength(Vec3(3.6, 0, 0)), 0.0);               // beyond it
    // v_c <- v_c (1 - dt redumax s^2 f_c): at s = 1/2, dt = 0.01: 1 - 0.025 f_c.
    const Vec3 f = law.velocity_factor(Vec3(2, 0, 0), 0.01);
    EXPECT_NEAR(f.x(), 0.975, 1e-15);
    EXPECT_NEAR(f.y(), 0.975, 1e-15);
    EXPECT_NEAR(f.z(), 0.9875, 1e-15);
    EXPECT_EQ(law.velocity_factor(Vec3(0, 0, 0), 0.01), Vec3(1, 1, 1));
    // A step longer than 1/redumax stops the particle, it does not reverse it.
    EXPECT_EQ(law.velocity_factor(Vec3(3.2, 0, 0), 1.0), Vec3(0, 0, 0.0));
}

TEST(DampingZone, FollowsAnObliqueDirectionAndADomain) {
    DampingZone z;
    z.limitmin = Vec3(0, 0, 0);
    z.limitmax = Vec3(1, 1, 0);   // the planes are normal to (1, 1, 0) / sqrt 2
    const DampingZoneLaw law(z);
    EXPECT_NEAR(law.strength(Vec3(1, 0, 5)), 0.25, 1e-12);     // d = 1/sqrt 2 = L / 2
    EXPECT_NEAR(law.strength(Vec3(-1, 2, 0)), 0.25, 1e-12);    // same plane
    // Domain: a triangle (0,0)-(4,0)-(0,4) in x-y, z in [-1, 1].
    DampingZone zd = zone_x();
    zd.has_domain = true;
    zd.domain_xy = {0, 0, 4, 0, 0, 4};
    zd.domain_zmin = -1;
    zd.domain_zmax = 1;
    const DampingZoneLaw dl(zd);
    EXPECT_NEAR(dl.strength(Vec3(2, 1, 0)), 0.25, 1e-15);
    EXPECT_EQ(dl.strength(Vec3(2, 2.5, 0)), 0.0);   // outside the triangle
    EXPECT_EQ(dl.strength(Vec3(2, 1, 1.5)), 0.0);   // above zmax
}

TEST(DampingZone, RefusesDegenerateZones) {
    DampingZone z = zone_x();
    z.limitmax = z.limitmin;
    EXPECT_THROW(DampingZoneLaw{z}, RunError);
    z = zone_x();
    z.redumax = -1;
    EXPECT_THROW(DampingZoneLaw{z}, RunError);
    z = zone_x();
    z.has_domain = true;
    z.domain_xy = {0, 0, 1, 1};
    EXPECT_THROW(DampingZoneLaw{z}, RunError);
}
