// The box and cylinder absorbers (waves/damping_box.hpp, waves/damping_cylinder.hpp), with
// DualSPHysics 5's semantics: the free inner box, the band up to the outer box on each
// active side, the deepest side at a corner, the overlimit shell, inactive sides closed at
// the inner box; the annulus around an unbounded axis; and the refused configurations.
// Expected values are worked out by hand from the geometry in each comment.
#include "surge/core/errors.hpp"
#include "surge/solver/waves/damping_box.hpp"
#include "surge/solver/waves/damping_cylinder.hpp"
#include "surge/solver/waves/damping_zone.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace surge;
using namespace surge::solver;

namespace {
// Inner box [1, 2] x [-1, 1] x [-1, 1]; outer [0, 4] x [-2, 2] x [-1, 3]; overlimit 0.5.
// Band widths: left 1, right 2, front 1, back 1, bottom 0 (no band), top 2.
DampingBox box() {
    DampingBox b;
    b.limitmin_ini = Vec3(1, -1, -1);
    b.limitmin_end = Vec3(2, 1, 1);
    b.limitmax_ini = Vec3(0, -2, -1);
    b.limitmax_end = Vec3(4, 2, 3);
    b.overlimit = 0.5;
    b.redumax = 10;
    b.factorxyz = Vec3(1, 1, 0.5);
    return b;
}
}  // namespace

TEST(DampingBox, GrowsAcrossEachActiveBandAndTheDeepestSideWins) {
    const DampingBoxLaw law(box());
    EXPECT_EQ(law.strength(Vec3(1.5, 0, 0)), 0.0);              // inside the free box
    EXPECT_EQ(law.strength(Vec3(2, 1, 1)), 0.0);                // on its corner
    EXPECT_NEAR(law.strength(Vec3(3, 0, 0)), 0.25, 1e-15);      // right: (3 - 2) / 2
    EXPECT_NEAR(law.strength(Vec3(0.5, 0, 0)), 0.25, 1e-15);    // left: (1 - 0.5) / 1
    EXPECT_NEAR(law.strength(Vec3(1.5, -1.75, 0)), 0.5625, 1e-15);   // front: 0.75 / 1
    EXPECT_NEAR(law.strength(Vec3(1.5, 0, 2)), 0.25, 1e-15);    // top: (2 - 1) / 2
    // Corner: right 0.5, back 0.8: the deeper side, not a sum.
    EXPECT_NEAR(law.strength(Vec3(3, 1.8, 0)), 0.64, 1e-15);
    EXPECT_EQ(law.strength(Vec3(4, 0, 0)), 1.0);                // the outer face
    EXPECT_EQ(law.strength(Vec3(4.4, 0, 0)), 1.0);              // the overlimit shell
    EXPECT_EQ(law.strength(Vec3(4.6, 0, 0)), 0.0);              // beyond it
    // The bottom has no band (both boxes end at z = -1): below it lies only the overlimit
    // shell, which is fully damped, as in DualSPHysics.
    EXPECT_EQ(law.strength(Vec3(1.5, 0, -1.2)), 1.0);
    EXPECT_EQ(law.strength(Vec3(1.5, 0, -1.6)), 0.0);
    // The reduction of damping_law.hpp: at s = 1/2, dt = 0.01: 1 - 0.025 f_c.
    const Vec3 f = law.velocity_factor(Vec3(3, 0, 0), 0.01);
    EXPECT_NEAR(f.x(), 0.975, 1e-15);
    EXPECT_NEAR(f.z(), 0.9875, 1e-15);
    EXPECT_EQ(law.velocity_factor(Vec3(1.5, 0, 0), 0.01), Vec3(1, 1, 1));
}

TEST(DampingBox, InactiveSidesEndTheAbsorberAtTheInnerBox) {
    DampingBox b = box();
    b.right = false;
    b.top = false;
    const DampingBoxLaw law(b);
    EXPECT_EQ(law.strength(Vec3(3, 0, 0)), 0.0);                // past the inner box's right face
    EXPECT_EQ(law.strength(Vec3(4.4, 0, 0)), 0.0);
    EXPECT_EQ(law.strength(Vec3(1.5, 0, 2)), 0.0);              // above it
    EXPECT_NEAR(law.strength(Vec3(0.5, 0, 0)), 0.25, 1e-15);    // left still damps
    // Beyond an inactive side the fluid is outside the absorber even in an active band.
    EXPECT_EQ(law.strength(Vec3(0.5, 0, 1.5)), 0.0);
}

// A box open only to +x whose inner box reaches far in y and z acts as the plane zone
// between x = 2 and x = 4: the same s to the last bit (both divide x - 2 by 2).
TEST(DampingBox, OneSidedBoxIsThePlaneZone) {
    DampingBox b;
    b.limitmin_ini = Vec3(-10, -10, -10);
    b.limitmin_end = Vec3(2, 10, 10);
    b.limitmax_ini = b.limitmin_ini;
    b.limitmax_end = Vec3(4, 10, 10);
    b.overlimit = 0.5;
    b.left = b.front = b.back = b.bottom = b.top = false;
    DampingZone z;
    z.limitmin = Vec3(2, 0, 0);
    z.limitmax = Vec3(4, 0, 0);
    z.overlimit = 0.5;
    const DampingBoxLaw bl(b);
    const DampingZoneLaw zl(z);
    int damped = 0;
    for (double x = 0; x <= 5; x += 0.0625)
        for (double zz = -1; zz <= 1; zz += 0.5) {
            const Vec3 r(x, 0.25 * zz, zz);
            EXPECT_EQ(bl.strength(r), zl.strength(r)) << "x " << x << " z " << zz;
            EXPECT_EQ(bl.velocity_factor(r, 1e-3), zl.velocity_factor(r, 1e-3));
            damped += zl.strength(r) > 0;
        }
    EXPECT_EQ(damped, 5 * 40);   // x in (2, 4.5]: 40 samples of 1/16 at each of 5 heights
}

TEST(DampingBox, RefusesBoxesThatDoNotNest) {
    DampingBox b = box();
    b.limitmin_end.x() = 0.5;   // end before ini
    EXPECT_THROW(DampingBoxLaw{b}, RunError);
    b = box();
    b.limitmax_end.y() = 0.5;   // the outer box cuts the inner one
    EXPECT_THROW(DampingBoxLaw{b}, RunError);
    b = box();
    b.left = b.right = b.front = b.back = b.bottom = b.top = false;
    EXPECT_THROW(DampingBoxLaw{b}, RunError);
    b = box();
    b.redumax = -1;
    EXPECT_THROW(DampingBoxLaw{b}, RunError);
}

TEST(DampingCylinder, GrowsWithTheDistanceFromTheAxis) {
    DampingCylinder c;
    c.point1 = Vec3(0, 0, 0);
    c.point2 = Vec3(0, 0, 2);
    c.radius_min = 1;
    c.radius_max = 3;
    c.overlimit = 0.5;
    const DampingCylinderLaw law(c);
    EXPECT_EQ(law.strength(Vec3(0.5, 0, 0)), 0.0);              // inside radius_min
    EXPECT_EQ(law.strength(Vec3(1, 0, 0)), 0.0);                // on it
    EXPECT_NEAR(law.strength(Vec3(2, 0, 5)), 0.25, 1e-15);      // (2 - 1) / 2; the axis is unbounded
    EXPECT_NEAR(law.strength(Vec3(0, -2.5, -7)), 0.5625, 1e-15);
    EXPECT_EQ(law.strength(Vec3(3.3, 0, 0)), 1.0);              // the overlimit band
    EXPECT_EQ(law.strength(Vec3(3.6, 0, 0)), 0.0);
    // An oblique axis along (1, 1, 0): (1, -1, 0) lies sqrt 2 from it.
    c.point2 = Vec3(1, 1, 0);
    c.radius_min = 0;
    c.radius_max = 2 * std::sqrt(2.0);
    const DampingCylinderLaw oblique(c);
    EXPECT_NEAR(oblique.strength(Vec3(1, -1, 0)), 0.25, 1e-12);
    EXPECT_NEAR(oblique.strength(Vec3(6, 4, 0)), 0.25, 1e-12);  // same distance further along
}

TEST(DampingCylinder, RefusesDegenerateCylinders) {
    DampingCylinder c;
    c.point1 = c.point2 = Vec3(1, 1, 1);
    c.radius_max = 1;
    EXPECT_THROW(DampingCylinderLaw{c}, RunError);
    c.point2 = Vec3(1, 1, 2);
    c.radius_min = 2;   // above radius_max
    EXPECT_THROW(DampingCylinderLaw{c}, RunError);
    c.radius_min = 0;
    c.overlimit = -1;
    EXPECT_THROW(DampingCylinderLaw{c}, RunError);
}
