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
    r.axis_p2 = Vec3(1, 1, 0);   // about +y through (1, 0, 0)
    g.segments = {r};
    ImposedMotion m(g, {11});
    const RigidPose p = m.pose(1.0);   // a quarter turn
    const Vec3 x = p.position(Vec3(2, 0, 0));
    // Right-hand rotation about +y maps +x to -z.
    EXPECT_NEAR((x - Vec3(1, 0, -1)).norm(), 0, 1e-12);
    // Velocity of a rigid rotation: ω × (x − p1), |v| = ω R.
    const Vec3 v = p.velocity(x);
    EXPECT_NEAR(v.norm(), M_PI / 2, 1e-12);
    EXPECT_NEAR(v.dot(x - Vec3(1, 0, 0)), 0, 1e-12);
}

TEST(Motion, UnknownKindAndFloatingsAreClearErrors) {
    MotionGroup g;
    g.segments = {seg("mvrotsinu", 1, -1)};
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
