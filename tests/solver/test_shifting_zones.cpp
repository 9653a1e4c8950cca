// ShiftingZones (terms/shifting_zones.hpp): which fluid particles DualSPHysics' shifting zones
// hold. A box by its corner and size, bounds included; a parallelepiped turned 45 degrees
// about y; in 2-D only x and z count; no zone: everywhere.
#include "surge/solver/terms/shifting_zones.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace surge;
using surge::solver::ShiftingZones;

namespace {
ShiftingZone box(const Vec3& origin, const Vec3& size) {
    ShiftingZone z;
    z.origin = origin;
    z.ex = Vec3(size.x(), 0, 0), z.ey = Vec3(0, size.y(), 0), z.ez = Vec3(0, 0, size.z());
    return z;
}
}  // namespace

TEST(ShiftingZones, NoZoneIsEverywhere) {
    const ShiftingZones<3> none(std::vector<ShiftingZone>{});
    EXPECT_TRUE(none.everywhere());
    EXPECT_TRUE(none.contains(Vec3(1e6, -1e6, 3)));
}

TEST(ShiftingZones, ABoxHoldsItsInsideAndItsBounds) {
    const ShiftingZones<3> z({box(Vec3(1, 0, 0), Vec3(2, 1, 0.5))});
    EXPECT_FALSE(z.everywhere());
    EXPECT_TRUE(z.contains(Vec3(2, 0.5, 0.25)));
    EXPECT_TRUE(z.contains(Vec3(1, 0, 0)));        // the corners, as DualSPHysics' min-max test
    EXPECT_TRUE(z.contains(Vec3(3, 1, 0.5)));
    EXPECT_FALSE(z.contains(Vec3(3.001, 0.5, 0.25)));
    EXPECT_FALSE(z.contains(Vec3(2, 0.5, -0.001)));
    EXPECT_FALSE(z.contains(Vec3(2, 1.2, 0.25)));   // 3-D: y counts
    const ShiftingZones<2> flat({box(Vec3(1, 0, 0), Vec3(2, 0, 0.5))});
    EXPECT_TRUE(flat.contains(Vec3(2, 7, 0.25)));  // 2-D: y does not
}

TEST(ShiftingZones, ATurnedZoneHoldsWhatItsEdgesSpan) {
    // The square [0, 1] x [0, 1] in x-z turned by 45 degrees about y: its edges run along
    // (1, 0, -1)/sqrt2 and (1, 0, 1)/sqrt2 from the origin (a diamond with corners at x = 0,
    // sqrt2 / 2 and sqrt2).
    const double r = std::sqrt(0.5);
    ShiftingZone z;
    z.ex = Vec3(r, 0, -r), z.ey = Vec3(0, 1, 0), z.ez = Vec3(r, 0, r);
    const ShiftingZones<3> d({z});
    EXPECT_TRUE(d.contains(Vec3(r, 0.5, 0)));           // the centre
    EXPECT_TRUE(d.contains(Vec3(1.3, 0.5, 0)));         // near the far corner, x = sqrt2
    EXPECT_FALSE(d.contains(Vec3(1.5, 0.5, 0)));
    EXPECT_FALSE(d.contains(Vec3(0.2, 0.5, 0.5)));      // inside the unturned square, outside the diamond
    EXPECT_FALSE(d.contains(Vec3(r, 1.5, 0)));
    const ShiftingZones<2> d2({z});
    EXPECT_TRUE(d2.contains(Vec3(r, 9, 0)));
    EXPECT_FALSE(d2.contains(Vec3(0.2, 0, 0.5)));
    // 2-D: edges with a y component still span the zone in x-z.
    ShiftingZone tilted = z;
    tilted.ex.y() = 0.3, tilted.ez.y() = -0.2;
    EXPECT_TRUE(ShiftingZones<2>({tilted}).contains(Vec3(r, 0, 0)));
    EXPECT_TRUE(ShiftingZones<2>({tilted}).contains(Vec3(1.3, 0, 0)));
    // Two zones: either holds.
    const ShiftingZones<3> two({z, box(Vec3(5, 0, 0), Vec3(1, 1, 1))});
    EXPECT_TRUE(two.contains(Vec3(5.5, 0.5, 0.5)));
    EXPECT_TRUE(two.contains(Vec3(r, 0.5, 0)));
    EXPECT_FALSE(two.contains(Vec3(3, 0.5, 0.5)));
}
