// Imposed boundary motion (casedef/motion): poses against closed-form trajectories, and
// moving particles in a Simulation following them.
#include "surge/core/errors.hpp"
#include "surge/solver/waves/motion.hpp"
#include "surge/solver/simulation.hpp"
#include "test_cases.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace surge;
using namespace surge::solver;

namespace {
MotionSegment seg(const std::string& kind, double duration, int next) {
    MotionSegment s;
    s.kind = kind;
    s.duration = duration;
    s.next = next;
    return s;
}
}  // namespace

TEST(Motion, ChainOfRectNullRectaceSinu) {
    MotionGroup g;
    auto a = seg("mvrect", 1.0, 1);
    a.velocity = Vec3(0.5, 0, 0);
    auto b = seg("mvnull", 0.5, 2);
    auto c = seg("mvrectace", 1.0, 3);
    c.velocity = Vec3(0, 0, 1);
    c.acceleration = Vec3(0, 0, -2);
    auto d = seg("mvrectsinu", 0, -1);
    d.freq = Vec3(2, 0, 0);
    d.ampl = Vec3(0.1, 0, 0);
    d.phase = Vec3(0.3, 0, 0);
    g.segments = {a, b, c, d};
    ImposedMotion m(g, {11});
    const Vec3 r0(1, 0, 1);
    EXPECT_NEAR((m.pose(0.4).position(r0) - Vec3(1.2, 0, 1)).norm(), 0, 1e-14);
    EXPECT_NEAR(m.pose(0.4).lin_vel.x(), 0.5, 1e-14);
    EXPECT_NEAR((m.pose(1.3).position(r0) - Vec3(1.5, 0, 1)).norm(), 0, 1e-14);
    EXPECT_EQ(m.pose(1.3).lin_vel.norm(), 0);
    // After 0.6 s of mvrectace: z = 0.6 - 0.36, w = 1 - 1.2.
    const RigidPose p = m.pose(2.1);
    EXPECT_NEAR(p.position(r0).z(), 1 + 0.6 - 0.36, 1e-12);
    EXPECT_NEAR(p.lin_vel.z(), 1 - 1.2, 1e-12);
    // mvrectsinu, 0.25 s into it: x = A (sin(2π f τ + φ) − sin φ).
    const double tau = 0.25, om = 2 * M_PI * 2;
    const RigidPose q = m.pose(2.5 + tau);
    EXPECT_NEAR(q.position(r0).x(), 1.5 + 0.1 * (std::sin(om * tau + 0.3) - std::sin(0.3)), 1e-12);
    EXPECT_NEAR(q.lin_vel.x(), 0.1 * om * std::cos(om * tau + 0.3), 1e-12);
}

TEST(Motion, RotationAboutAxis) {
    MotionGroup g;
    auto r = seg("mvrot", 0, -1);
    r.ang_velocity = 90;   // deg/s
    r.axis_p1 = Vec3(1, 0, 0);
    r.axis_p2 = Vec3(1, 1, 0);   // along +y through (1, 0, 0)
    g.segments = {r};
    ImposedMotion m(g, {11});
    const RigidPose p = m.pose(1.0);   // a quarter turn
    const Vec3 x = p.position(Vec3(2, 0, 0));
    // As DualSPHysics' MatrixRot(ang, axisp1, axisp2) (JMotionObj): clockwise seen looking
    // from axisp1 to axisp2, a right-hand turn about -y, which maps +x to +z (a right-hand
    // one about +y would give -z).
    EXPECT_NEAR((x - Vec3(1, 0, 1)).norm(), 0, 1e-12);
    EXPECT_NEAR((p.ang_vel - Vec3(0, -M_PI / 2, 0)).norm(), 0, 1e-12);
    // Velocity of a rigid rotation: ω × (x − p1), |v| = ω R.
    const Vec3 v = p.velocity(x);
    EXPECT_NEAR(v.norm(), M_PI / 2, 1e-12);
    EXPECT_NEAR(v.dot(x - Vec3(1, 0, 0)), 0, 1e-12);
}

TEST(Motion, UnknownKindAndFloatingsAreClearErrors) {
    MotionGroup g;
    g.segments = {seg("mvbogus", 1, -1)};
    EXPECT_THROW(ImposedMotion(g, {11}), RunError);
    CaseModel m = test::still_tank_2d(0.1, 0.1, 0.01, 1);
    m.floatings.push_back(FloatingBody{});
    try {
        Simulation::create(m);
        FAIL() << "floating case accepted";
    } catch (const RunError& e) {
        EXPECT_NE(std::string(e.what()).find("floating"), std::string::npos);
    }
}

TEST(Motion, MovingWallParticlesFollowTheirMotion) {
    // Mark the right wall of a small tank as a moving group that translates at 0.1 m/s.
    CaseModel m = test::still_tank_2d(0.2, 0.1, 0.01, 2);
    const std::uint16_t mk_moving = 12;
    std::size_t moved = 0;
    for (std::size_t i = 0; i < m.particles.size(); ++i)
        if (m.particles.type[i] == ParticleType::Fixed && m.particles.pos[3 * i] > 0.2) {
            m.particles.type[i] = ParticleType::Moving;
            m.particles.mk[i] = mk_moving;
            ++moved;
        }
    m.mks.push_back({mk_moving, 1, ParticleType::Moving, moved});
    MotionGroup g;
    g.mkbounds = {1};
    auto s = seg("mvrect", 0, -1);
    s.velocity = Vec3(0.1, 0, 0);
    g.segments = {s};
    m.motions.push_back(g);
    auto sim = Simulation::create(m);
    const auto before = sim->snapshot();
    for (int i = 0; i < 50; ++i) sim->advance();
    const auto after = sim->snapshot();
    const double t = sim->time();
    ASSERT_GT(t, 0);
    std::size_t checked = 0;
    for (std::size_t i = 0; i < after.size(); ++i) {
        if (after.type[i] != ParticleType::Moving) continue;
        ASSERT_EQ(after.id[i], before.id[i]);
        EXPECT_NEAR(after.pos[3 * i] - before.pos[3 * i], 0.1 * t, 1e-12);
        EXPECT_EQ(after.pos[3 * i + 2], before.pos[3 * i + 2]);
        EXPECT_FLOAT_EQ(after.vel[3 * i], 0.1f);
        ++checked;
    }
    EXPECT_EQ(checked, moved);
}

// The motion kinds added for DualSPHysics' other objreal motions (issue 16): each pose
// against its closed form, chained with next= as DualSPHysics chains them (velini / phase
// left out: the segment starts from the previous one's running velocity or phase).
namespace {
constexpr double kDeg = M_PI / 180;

MotionSegment about_z(const std::string& kind, double duration, int next) {
    auto s = seg(kind, duration, next);
    // From above down to (1, 0, 0): DualSPHysics turns clockwise looking from axisp1 to
    // axisp2 (RotationAboutAxis), a right-hand turn about +z here.
    s.axis_p1 = Vec3(1, 0, 2);
    s.axis_p2 = Vec3(1, 0, 0);
    return s;
}

// Right-hand turn by theta (rad) of x about +z through (1, 0, 0).
Vec3 turned(const Vec3& x, double theta) {
    const Vec3 c(1, 0, 0);
    return Eigen::AngleAxisd(theta, Vec3::UnitZ()) * (x - c) + c;
}
}  // namespace

TEST(Motion, RotAceStartsFromVeliniThenFromThePreviousSpeed) {
    MotionGroup g;
    auto a = about_z("mvrotace", 1.0, 1);
    a.ang_velocity = 180;     // velini, deg/s
    a.ang_acceleration = 90;  // deg/s^2
    auto b = about_z("mvrotace", 1.0, -1);
    b.ang_acceleration = -60;
    b.vel_prev = true;  // no velini: 180 + 90 = 270 deg/s
    g.segments = {a, b};
    ImposedMotion m(g, {11});
    const Vec3 r0(2, 0, 0.5);
    // theta = w0 t + alpha t^2 / 2, omega = w0 + alpha t.
    const RigidPose p = m.pose(0.5);
    EXPECT_NEAR((p.position(r0) - turned(r0, (180 * 0.5 + 45 * 0.25) * kDeg)).norm(), 0, 1e-13);
    EXPECT_NEAR((p.ang_vel - Vec3(0, 0, (180 + 45) * kDeg)).norm(), 0, 1e-13);
    const double theta1 = (180 + 45) * kDeg, tau = 0.4;
    const RigidPose q = m.pose(1 + tau);
    EXPECT_NEAR((q.position(r0) - turned(r0, theta1 + (270 * tau - 30 * tau * tau) * kDeg)).norm(), 0, 1e-13);
    EXPECT_NEAR(q.ang_vel.z(), (270 - 60 * tau) * kDeg, 1e-13);
}

TEST(Motion, RectAceWithoutVeliniKeepsThePreviousVelocity) {
    MotionGroup g;
    auto a = seg("mvrectace", 1.0, 1);
    a.velocity = Vec3(1, 0, 0);
    a.acceleration = Vec3(0.5, 0, 0);
    auto b = seg("mvrectace", 0, -1);
    b.acceleration = Vec3(-0.1, 0, 0);
    b.vel_prev = true;  // starts at 1.5 m/s
    g.segments = {a, b};
    ImposedMotion m(g, {11});
    const RigidPose p = m.pose(1.5);
    EXPECT_NEAR(p.trans.x(), 1.25 + 1.5 * 0.5 - 0.05 * 0.25, 1e-13);
    EXPECT_NEAR(p.lin_vel.x(), 1.5 - 0.05, 1e-13);
}

TEST(Motion, CircularMotionsCarryTheBodyAroundWithoutTurningIt) {
    // DualSPHysics' mvcir: the reference point turns about the axis, the body translates
    // with it; a later mvcir* with the same ref continues from where the point is.
    MotionGroup g;
    auto a = about_z("mvcir", 1.0, 1);
    a.ang_velocity = 90;
    a.ref = Vec3(2, 0, 0);
    auto b = about_z("mvcirace", 0, -1);
    b.ang_acceleration = 30;
    b.vel_prev = true;  // 90 deg/s, as mvcir left it
    b.ref = Vec3(2, 0, 0);
    g.segments = {a, b};
    ImposedMotion m(g, {11});
    const Vec3 r0(2.5, 0, 1);  // a body point 0.5 m beside the ref and 1 m above
    const RigidPose p = m.pose(1.0);
    EXPECT_NEAR((p.rot - Eigen::Matrix3d::Identity()).norm(), 0, 0);
    EXPECT_NEAR((p.position(r0) - Vec3(1.5, 1, 1)).norm(), 0, 1e-13);  // ref at (1, 1, 0)
    // v = omega u x (c - p1), the same for every point: (pi/2) z x (0, 1, 0).
    EXPECT_NEAR((p.velocity(p.position(r0)) - Vec3(-M_PI / 2, 0, 0)).norm(), 0, 1e-13);
    EXPECT_EQ(p.ang_vel.norm(), 0);
    const double tau = 0.5, theta = M_PI / 2 + (90 * tau + 15 * tau * tau) * kDeg;
    const Vec3 c = turned(Vec3(2, 0, 0), theta);
    const RigidPose q = m.pose(1 + tau);
    EXPECT_NEAR((q.position(r0) - (r0 + c - Vec3(2, 0, 0))).norm(), 0, 1e-13);
    const Vec3 v = (90 + 30 * tau) * kDeg * Vec3::UnitZ().cross(c - Vec3(1, 0, 0));
    EXPECT_NEAR((q.lin_vel - v).norm(), 0, 1e-13);
}

TEST(Motion, SinusoidalRotationAndCircleKeepThePhaseAcrossSegments) {
    // theta = A (sin(2 pi f tau + phi) - sin phi); a segment without phase continues the
    // previous one's phase phi + 2 pi f duration (DualSPHysics' PhasePrev).
    MotionGroup g;
    auto a = about_z("mvrotsinu", 0.3, 1);
    a.sinu_freq = 1.5;
    a.sinu_ampl = 20;  // deg
    a.sinu_phase = 0.4;
    auto b = about_z("mvrotsinu", 0, -1);
    b.sinu_freq = 1.5;
    b.sinu_ampl = 20;
    b.phase_prev = true;
    g.segments = {a, b};
    ImposedMotion m(g, {11});
    const double om = 2 * M_PI * 1.5, amp = 20 * kDeg;
    const Vec3 r0(1.5, 0, 0);
    // With the phase carried on, the chain is one sinusoid: theta(t) = A (sin(om t + 0.4) - sin 0.4).
    for (double t : {0.1, 0.3, 0.45, 0.9}) {
        const RigidPose p = m.pose(t);
        const double theta = amp * (std::sin(om * t + 0.4) - std::sin(0.4));
        EXPECT_NEAR((p.position(r0) - turned(r0, theta)).norm(), 0, 1e-13) << t;
        EXPECT_NEAR(p.ang_vel.z(), amp * om * std::cos(om * t + 0.4), 1e-12) << t;
    }
    // mvcirsinu: the same angle carries a ref point around the axis.
    MotionGroup c;
    auto s = about_z("mvcirsinu", 0, -1);
    s.sinu_freq = 0.5;
    s.sinu_ampl = 90;
    s.sinu_phase = 0;
    s.ref = Vec3(1, 0, 3);  // on the axis: a circle of radius 0, no motion
    auto s2 = s;
    s2.ref = Vec3(3, 0, 0);
    c.segments = {s};
    EXPECT_NEAR(ImposedMotion(c, {11}).pose(0.7).trans.norm(), 0, 1e-15);
    c.segments = {s2};
    const double t = 0.7, theta = M_PI / 2 * std::sin(M_PI * t);
    const RigidPose q = ImposedMotion(c, {11}).pose(t);
    EXPECT_NEAR((q.trans - (turned(Vec3(3, 0, 0), theta) - Vec3(3, 0, 0))).norm(), 0, 1e-13);
}

TEST(Motion, RectSinuWithoutPhaseContinuesThePreviousPhase) {
    MotionGroup g;
    auto a = seg("mvrectsinu", 0.2, 1);
    a.freq = Vec3(2, 0, 0);
    a.ampl = Vec3(0.1, 0, 0);
    a.phase = Vec3(0.3, 0, 0);
    auto b = a;
    b.duration = 0;
    b.next = -1;
    b.phase = Vec3::Zero();
    b.phase_prev = true;
    g.segments = {a, b};
    ImposedMotion m(g, {11});
    const double om = 4 * M_PI, t = 0.35;
    EXPECT_NEAR(m.pose(t).trans.x(), 0.1 * (std::sin(om * t + 0.3) - std::sin(0.3)), 1e-14);
    EXPECT_NEAR(m.pose(t).lin_vel.x(), 0.1 * om * std::cos(om * t + 0.3), 1e-13);
}

namespace {
// The table of DualSPHysics' own motion test: rows at t = 10, 11, 13 s.
MotionSegment rect_file(double duration) {
    auto s = seg("mvrectfile", duration, -1);
    s.sample_time = {10, 11, 13};
    s.sample_pos = {Vec3(5, 2, 1), Vec3(7, 3, 0), Vec3(8, 0, 2)};
    return s;
}
}  // namespace

TEST(Motion, RectFileMovesByTheInterpolatedPositionSinceTheFirstRow) {
    // Position at file time t0 + tau, linear between rows, minus the first row's; the
    // velocity is the slope of the row interval; after the last row the body stays.
    MotionGroup g;
    auto w = seg("wait", 0.5, 1);
    g.segments = {w, rect_file(5)};
    ImposedMotion m(g, {11});
    const Vec3 r0(0, 0, 0);
    EXPECT_EQ(m.pose(0.4).position(r0).norm(), 0);
    EXPECT_NEAR((m.pose(1.0).trans - Vec3(1, 0.5, -0.5)).norm(), 0, 1e-13);
    EXPECT_NEAR((m.pose(1.0).lin_vel - Vec3(2, 1, -1)).norm(), 0, 1e-13);
    EXPECT_NEAR((m.pose(2.5).trans - Vec3(2.5, -0.5, 0)).norm(), 0, 1e-13);
    EXPECT_NEAR((m.pose(2.5).lin_vel - Vec3(0.5, -1.5, 1)).norm(), 0, 1e-13);
    EXPECT_NEAR((m.pose(4.0).trans - Vec3(3, -2, 1)).norm(), 0, 1e-13);
    EXPECT_EQ(m.pose(4.0).lin_vel.norm(), 0);
    // A chained segment starts from where the file left the body.
    MotionGroup h;
    auto a = rect_file(1);
    a.next = 1;
    auto b = seg("mvrect", 0, -1);
    b.velocity = Vec3(0, 0, 1);
    h.segments = {a, b};
    EXPECT_NEAR((ImposedMotion(h, {11}).pose(1.5).trans - Vec3(2, 1, -0.5)).norm(), 0, 1e-13);
}

TEST(Motion, RotFileTurnsByTheAngleSinceTheFirstRow) {
    MotionGroup g;
    auto s = about_z("mvrotfile", 0, -1);
    s.sample_time = {10, 11, 13};
    s.sample_ang = {30, 75, 20};  // deg
    g.segments = {s};
    ImposedMotion m(g, {11});
    const Vec3 r0(2, 0, 0);
    EXPECT_NEAR((m.pose(0.5).position(r0) - turned(r0, 22.5 * kDeg)).norm(), 0, 1e-13);
    EXPECT_NEAR(m.pose(0.5).ang_vel.z(), 45 * kDeg, 1e-13);
    EXPECT_NEAR((m.pose(2.0).position(r0) - turned(r0, 17.5 * kDeg)).norm(), 0, 1e-13);
    EXPECT_NEAR(m.pose(2.0).ang_vel.z(), -27.5 * kDeg, 1e-13);
    EXPECT_NEAR((m.pose(7.0).position(r0) - turned(r0, -10 * kDeg)).norm(), 0, 1e-13);
    EXPECT_EQ(m.pose(7.0).ang_vel.norm(), 0);
}

TEST(Motion, EveryNewKindsVelocityIsTheDerivativeOfItsPosition) {
    // Central difference of a body point's path with h = 1e-6 s against pose.velocity.
    // Truncation h^2/6 |x'''|: the fastest here is mvcirsinu, A = pi rad at 2 pi 1.5 rad/s,
    // peak rate A w = 29.6 rad/s and |x'''| <~ R (A w)^3 = 2 m * 2.6e4 /s^3 (R: the ref's radius),
    // so the error is <= 9e-9 m/s; round-off 2e-16 * 3 m / 2e-6 s ~ 3e-10 m/s. 1e-7 m/s is 11x
    // that bound. File motions are linear inside a row interval: the times avoid the rows.
    std::vector<MotionSegment> kinds;
    auto rotace = about_z("mvrotace", 0, -1);
    rotace.ang_velocity = 40;
    rotace.ang_acceleration = 25;
    auto cir = about_z("mvcir", 0, -1);
    cir.ang_velocity = 70;
    cir.ref = Vec3(2, 1, 0);
    auto cirace = cir;
    cirace.kind = "mvcirace";
    cirace.ang_acceleration = -20;
    auto rotsinu = about_z("mvrotsinu", 0, -1);
    rotsinu.sinu_freq = 1.5;
    rotsinu.sinu_ampl = 180;
    rotsinu.sinu_phase = M_PI / 2;
    auto cirsinu = rotsinu;
    cirsinu.kind = "mvcirsinu";
    cirsinu.ref = Vec3(3, 0, 1);
    auto rotfile = about_z("mvrotfile", 0, -1);
    rotfile.sample_time = {0, 1, 3};
    rotfile.sample_ang = {0, 50, -40};
    kinds = {rotace, cir, cirace, rotsinu, cirsinu, rect_file(0), rotfile};
    const Vec3 r0(1.7, 0.3, 0.4);
    const double h = 1e-6;
    for (const auto& k : kinds) {
        MotionGroup g;
        g.segments = {k};
        ImposedMotion m(g, {11});
        for (double t : {0.37, 1.61, 2.45}) {
            const Vec3 fd = (m.pose(t + h).position(r0) - m.pose(t - h).position(r0)) / (2 * h);
            const RigidPose p = m.pose(t);
            EXPECT_NEAR((p.velocity(p.position(r0)) - fd).norm(), 0, 1e-7) << k.kind << " t=" << t;
        }
    }
}
