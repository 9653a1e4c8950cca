// Euler-angle file motions (casedef/motion mvrotadvfile, mvpathfile): the rotation of three
// Euler angles against its two conventions, its angular velocity against the rate of the
// matrix, and the poses of the two motions against the formulas of docs/gencase.md written
// out independently here, with velocities against central differences of positions.
#include "surge/solver/waves/euler_angles.hpp"
#include "surge/solver/waves/motion.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace surge;
using namespace surge::solver;

namespace {
const Vec3 kAngles(0.3, -0.7, 1.1);   // rad

Eigen::Matrix3d about(const Vec3& axis, double angle) { return Eigen::AngleAxisd(angle, axis).toRotationMatrix(); }

// A file motion of two rows, t = 0 and 2 s, with the angles (deg) and positions given.
MotionSegment file_segment(const std::string& kind, const Vec3& ang0, const Vec3& ang1, const Vec3& p0, const Vec3& p1) {
    MotionSegment s;
    s.kind = kind;
    s.duration = 0;
    s.sample_time = {0.0, 2.0};
    s.sample_euler = {ang0, ang1};
    if (kind == "mvpathfile") s.sample_pos = {p0, p1};
    return s;
}

// |v(x) - (x(t+h) - x(t-h)) / 2h| at x = pose(t).position(r0), over a few points.
double velocity_error(const ImposedMotion& m, double t) {
    const double h = 1e-6;
    double worst = 0;
    for (const Vec3& r0 : {Vec3(0.4, 0.1, 0.2), Vec3(-1, 0.5, 2), Vec3(0, 0, 0)}) {
        const RigidPose p = m.pose(t);
        const Vec3 fd = (m.pose(t + h).position(r0) - m.pose(t - h).position(r0)) / (2 * h);
        worst = std::max(worst, (p.velocity(p.position(r0)) - fd).norm());
    }
    return worst;
}
}  // namespace

TEST(EulerAngles, IntrinsicIsTheExtrinsicSequenceReadBackwards) {
    const Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
    // Extrinsic XYZ: first about the fixed x, then y, then z.
    const Eigen::Matrix3d ext = about(z, kAngles[2]) * about(y, kAngles[1]) * about(x, kAngles[0]);
    EXPECT_LE((euler_rotation("XYZ", false, kAngles) - ext).norm(), 1e-15);
    EXPECT_LE((euler_rotation("XYZ", true, kAngles) - euler_rotation("ZYX", false, kAngles.reverse())).norm(), 1e-15);
    EXPECT_LE((euler_rotation("ZYZ", true, kAngles) - euler_rotation("ZYZ", false, kAngles.reverse())).norm(), 1e-15);
    // Intrinsic ZYZ as the body sees it: about z, then about the turned y, then the twice-turned z.
    const Eigen::Matrix3d r1 = about(z, kAngles[0]);
    const Eigen::Matrix3d r2 = about(r1 * y, kAngles[1]) * r1;
    const Eigen::Matrix3d r3 = about(r2 * z, kAngles[2]) * r2;
    EXPECT_LE((euler_rotation("ZYZ", true, kAngles) - r3).norm(), 1e-14);
}

TEST(EulerAngles, AngularVelocityIsTheRateOfTheRotation) {
    const Vec3 rate(0.4, 1.3, -0.8);
    const double h = 1e-6;
    for (const char* axes : {"XYZ", "ZYX", "ZYZ", "XZX"}) {
        for (bool intrinsic : {false, true}) {
            const Eigen::Matrix3d e = euler_rotation(axes, intrinsic, kAngles);
            const Eigen::Matrix3d de = (euler_rotation(axes, intrinsic, kAngles + h * rate) -
                                        euler_rotation(axes, intrinsic, kAngles - h * rate)) / (2 * h);
            const Eigen::Matrix3d w = de * e.transpose();   // [w]x
            const Vec3 want(w(2, 1), w(0, 2), w(1, 0));
            EXPECT_LE((euler_angular_velocity(axes, intrinsic, kAngles, rate) - want).norm(), 1e-8) << axes << intrinsic;
            EXPECT_LE((w + w.transpose()).norm(), 1e-8);   // skew
        }
    }
}

// One angle about y only: mvrotadvfile is mvrotfile about the y axis through the center.
TEST(EulerFileMotion, OneAngleAboutYIsTheTurnAboutTheCenter) {
    MotionGroup g;
    MotionSegment s = file_segment("mvrotadvfile", Vec3(0, 10, 0), Vec3(0, 70, 0), Vec3::Zero(), Vec3::Zero());
    s.center = Vec3(1, 0, 0.5);
    g.segments = {s};
    const ImposedMotion m(g, {11});
    for (double t : {0.5, 1.3, 3.0}) {
        const double turned = (t < 2 ? 30 * t : 60) * M_PI / 180;   // since the first row; held after the last
        const Vec3 r0(2, 0, 0.1);
        const Vec3 want = s.center + about(Vec3::UnitY(), turned) * (r0 - s.center);
        EXPECT_LE((m.pose(t).position(r0) - want).norm(), 1e-14) << t;
    }
    EXPECT_LE(velocity_error(m, 0.7), 1e-8);
    EXPECT_NEAR(m.pose(0.7).ang_vel.y(), 30 * M_PI / 180, 1e-14);
}

// mvpathfile: x' = C + D + R (x - C) with movecenter, x' = C + R (x + D - C) without, R the
// turn since the first row E(a) E(a0)^T and D the path since its first row.
TEST(EulerFileMotion, PathWithAndWithoutMovingCenter) {
    const Vec3 a0(5, -10, 20), a1(35, 50, -40), p0(0.1, 0.2, 0.3), p1(1.1, -0.8, 0.7), c(0.3, 0.2, -0.4);
    for (bool intrinsic : {false, true}) {
        for (bool movecenter : {true, false}) {
            MotionGroup g;
            MotionSegment s = file_segment("mvpathfile", a0, a1, p0, p1);
            s.euler_axes = "ZYZ";
            s.euler_intrinsic = intrinsic;
            s.center = c;
            s.movecenter = movecenter;
            g.segments = {s};
            const ImposedMotion m(g, {11});
            const double t = 1.5, deg = M_PI / 180;
            const Vec3 a = (a0 + (a1 - a0) * t / 2) * deg, d = (p1 - p0) * t / 2;
            const Eigen::Matrix3d r = euler_rotation("ZYZ", intrinsic, a) * euler_rotation("ZYZ", intrinsic, a0 * deg).transpose();
            const Vec3 x(0.5, -0.2, 1.0);
            const Vec3 want = movecenter ? Vec3(c + d + r * (x - c)) : Vec3(c + r * (x + d - c));
            EXPECT_LE((m.pose(t).position(x) - want).norm(), 1e-14) << intrinsic << movecenter;
            EXPECT_LE(velocity_error(m, t), 1e-8) << intrinsic << movecenter;
        }
    }
}

// After an mvrect, the turn applies about the center to the body where the mvrect left it.
TEST(EulerFileMotion, ChainsAfterATranslation) {
    MotionGroup g;
    MotionSegment a;
    a.kind = "mvrect";
    a.duration = 1;
    a.velocity = Vec3(0.5, 0, 0);
    a.next = 1;
    MotionSegment b = file_segment("mvrotadvfile", Vec3(0, 0, 0), Vec3(0, 0, 90), Vec3::Zero(), Vec3::Zero());
    b.center = Vec3(0, 0, 0);
    g.segments = {a, b};
    const ImposedMotion m(g, {11});
    // At t = 2: moved by (0.5, 0, 0), then turned by 45 deg about z through the origin.
    const Vec3 r0(1, 0, 0);
    const Vec3 want = about(Vec3::UnitZ(), M_PI / 4) * Vec3(1.5, 0, 0);
    EXPECT_LE((m.pose(2.0).position(r0) - want).norm(), 1e-14);
    EXPECT_LE(velocity_error(m, 2.0), 1e-8);
}
