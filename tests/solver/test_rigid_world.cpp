// ODE rigid bodies alone (no fluid), through RigidWorld as the coupling uses it:
// a block on a 1:10 slope slides as Coulomb's law says, or sticks.
#include "surge/solver/bodies/rigid_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace surge;
using namespace surge::solver;

namespace {
constexpr double kG = 9.81;
const double kTheta = std::atan(0.1);  // 1:10 slope

Eigen::Matrix3d slope_rotation() {
    // Local x along the slope (rising to +x), local z along its normal.
    return Eigen::AngleAxisd(-kTheta, Vec3::UnitY()).toRotationMatrix();
}

struct SlopeRig {
    Vec3 along{std::cos(kTheta), 0, std::sin(kTheta)};
    Vec3 normal{-std::sin(kTheta), 0, std::cos(kTheta)};
    std::unique_ptr<RigidWorld> world;
    int body = -1;
    Vec3 start;

    SlopeRig(double mu, bool planar) {
        ContactSettingsOde cs;
        cs.allowed_overlap = 0.5 * 0.00125;  // distancedp 0.5 at the study's dp
        world = std::make_unique<RigidWorld>(Vec3(0, 0, -kG), cs);
        CollisionGeometry slope;
        slope.kind = CollisionGeometry::Kind::Box;
        slope.size = Vec3(4, 1, 0.2);
        slope.rotation = slope_rotation();
        slope.center = -0.1 * normal;
        ContactMaterial m;
        m.kfric = mu;
        world->add_fixed(slope, m);

        const double a = 0.01, rho = 2015;  // B111 boulder
        RigidBodySpec s;
        s.mass = rho * a * a * a;
        s.inertia = Eigen::Matrix3d::Identity() * s.mass * a * a / 6;
        s.center = 1.0 * along + 0.5 * a * normal;
        s.shape.kind = CollisionGeometry::Kind::Box;
        s.shape.size = Vec3(a, a, a);
        s.shape.rotation = slope_rotation();
        s.shape.center = s.center;
        s.material = m;
        if (planar) {  // a 2-D case: x-z translation and rotation about y only
            s.translation_dof = Vec3(1, 0, 1);
            s.rotation_dof = Vec3(0, 1, 0);
        }
        body = world->add_body(s);
        start = s.center;
    }
    double travelled() const { return (world->state(body).center - start).norm(); }
};
}  // namespace

class SlidingBlock : public ::testing::TestWithParam<bool> {};

TEST_P(SlidingBlock, FollowsCoulombOnSlope) {
    const double mu = 0.05;
    SlopeRig rig(mu, GetParam());
    const double dt = 1e-4;
    const double accel = kG * (std::sin(kTheta) - mu * std::cos(kTheta));
    double worst = 0;
    for (int i = 1; i <= 5000; ++i) {
        rig.world->step(dt, {}, {});
        const double t = i * dt;
        if (i % 500 == 0) {
            // Exact: x = a t^2 / 2. The discrete solver integrates x with semi-implicit Euler
            // (error a t dt / 2, 0.1 % at t = 0.1 s), and the contact layer lets the block settle
            // by at most distancedp*dp normal to the slope, which does not move it along it.
            const double expected = 0.5 * accel * t * t;
            const double rel = std::abs(rig.travelled() - expected) / expected;
            worst = std::max(worst, rel);
            EXPECT_LT(rel, 0.01) << "t = " << t;
        }
    }
    RecordProperty("worst_relative_error", std::to_string(worst));
    // It slides down the slope (towards -x), not up.
    EXPECT_LT(rig.world->state(rig.body).center.x(), rig.start.x());
}

TEST_P(SlidingBlock, StaticFrictionHoldsIt) {
    SlopeRig rig(0.6, GetParam());  // tan(theta) = 0.1 < 0.6: it must stick
    for (int i = 0; i < 10000; ++i) rig.world->step(1e-4, {}, {});
    EXPECT_LT(rig.travelled(), 1e-4);
}

INSTANTIATE_TEST_SUITE_P(ThreeDAndPlanar, SlidingBlock, ::testing::Values(false, true));

TEST(RigidWorld, FrictionCoefficientAndCombination) {
    ContactMaterial a{0.6, 0.7, 0.2}, b{0.5, -1, 0.0};
    ContactMaterial m = combine(a, b);
    EXPECT_DOUBLE_EQ(m.kfric, 0.5);
    EXPECT_DOUBLE_EQ(m.sfric, 0.5);      // b has no static value: its kinetic one
    EXPECT_DOUBLE_EQ(m.restitution, 0.1);
    EXPECT_DOUBLE_EQ(friction_coefficient(a, 0.0, 1e-3), 0.7);
    EXPECT_DOUBLE_EQ(friction_coefficient(a, 1.0, 1e-3), 0.6);
}

// Contacts switched off (chrono collision activate="false"): a box dropped onto a fixed
// slab falls through it on the free-fall track of the integrator, x_n = g dt^2 n (n + 1)/2;
// with contacts it comes to rest on the slab's top.
TEST(RigidWorld, WithoutContactsABodyFallsThroughTheBed) {
    for (bool collide : {true, false}) {
        ContactSettingsOde cs;
        cs.collide = collide;
        RigidWorld w(Vec3(0, 0, -kG), cs);
        CollisionGeometry bed;
        bed.kind = CollisionGeometry::Kind::Box;
        bed.size = Vec3(2, 2, 0.2);
        bed.center = Vec3(0, 0, -0.1);   // top at z = 0
        w.add_fixed(bed, ContactMaterial{});
        RigidBodySpec s;
        s.mass = 1;
        s.inertia = Eigen::Matrix3d::Identity() * 0.1;
        s.center = Vec3(0, 0, 0.06);
        s.shape.kind = CollisionGeometry::Kind::Box;
        s.shape.size = Vec3(0.1, 0.1, 0.1);
        s.shape.center = s.center;
        const int b = w.add_body(s);
        const int n = 400;   // 0.4 s: 0.78 m of free fall
        for (int i = 0; i < n; ++i) w.step(1e-3, {}, {});
        const BodyState st = w.state(b);
        if (collide) {
            EXPECT_NEAR(st.center.z(), 0.05, 2e-3);          // resting on the top (ODE's overlap and ERP)
            EXPECT_NEAR(st.contact_force.z(), kG, 0.05 * kG);   // at rest the contact carries the weight
        } else {
            EXPECT_NEAR(st.center.z(), 0.06 - kG * 1e-6 * n * (n + 1) / 2, 1e-12);
            EXPECT_EQ(st.contact_force.norm(), 0.0);
        }
    }
}

TEST(RigidWorld, FreeFallAndStateRoundTrip) {
    ContactSettingsOde cs;
    RigidWorld w(Vec3(0, 0, -kG), cs);
    RigidBodySpec s;
    s.mass = 1;
    s.inertia = Eigen::Matrix3d::Identity() * 0.1;
    s.shape.size = Vec3(0.1, 0.1, 0.1);
    int b = w.add_body(s);
    for (int i = 0; i < 100; ++i) w.step(1e-3, {Vec3(1, 0, 0)}, {});
    BodyState st = w.state(b);
    // Semi-implicit Euler: v_n = n a dt exactly, x_n = a dt^2 n (n + 1)/2.
    EXPECT_NEAR(st.linear_velocity.z(), -kG * 0.1, 1e-12);
    EXPECT_NEAR(st.center.z(), -kG * 1e-6 * 100 * 101 / 2, 1e-12);
    EXPECT_NEAR(st.center.x(), 1e-6 * 100 * 101 / 2, 1e-12);
    // Restoring a state and stepping reproduces the same trajectory bit for bit.
    RigidWorld w2(Vec3(0, 0, -kG), cs);
    int b2 = w2.add_body(s);
    w2.set_state(b2, st);
    w.step(1e-3, {}, {});
    w2.step(1e-3, {}, {});
    EXPECT_EQ(w.state(b).center.z(), w2.state(b2).center.z());
}

// Froude similarity of the contact model alone (issue 18: the study compares boulders at
// scale 1 and 20). Under Froude scaling (lengths and dp x S, times and dt x sqrt(S),
// velocities x sqrt(S), masses x S^3, g unchanged) the semi-implicit Euler step, ERP
// (a fraction per step), the contact layer (distancedp * dp) and the contact compliance
// (CFM = contact_compliance * dt / m) are exactly similar. Two contact constants are
// absolute speeds, not scaled; their effect on a slide is bounded by theory:
// - stick speed v_s = 1e-3 m/s: the static coefficient takes over for the last v_s of the
//   slide, which moves the stopping point by at most v_s^2 / (2 mu_k g) = 8.5e-8 m at
//   either scale (in scale-1 units), 1e-5 of the ~8 mm the block travels;
// - bounce threshold 1e-3 m/s: impacts below it stay inelastic; with restitution 0.3 a
//   bounce at that speed rises e^2 v^2 / (2 g) ~ 5e-9 m.
// So the scale-20 track divided by S must follow the scale-1 track to 1e-4 of its length
// (ten times the larger bound). A stick speed of 0.1 m/s would move it by 11 % and fail,
// and so did the fixed CFM of 1e-9 the contacts had before (1.3 %: 2e-7 of B111's 1/m at
// scale 1, 3.6e-4 at scale 20, enough to change its bounces). The block is B111 (1 cm,
// 2015 kg/m^3), dropped from 2 mm onto the bed at 0.3 m/s along x, with static 0.8 /
// kinetic 0.6 friction and restitution 0.3: it bounces, slides and stops.
namespace {
struct FroudeSlide {
    std::vector<double> x;   // displacement along x at each step, scale-1 units
    double final_speed = 0;  // m/s, scale-1 units
};

FroudeSlide slide_at_scale(double S, bool planar) {
    const double dp = 0.0025 * S, dt = 1e-5 * std::sqrt(S);
    ContactSettingsOde cs;
    cs.allowed_overlap = 0.5 * dp;
    RigidWorld w(Vec3(0, 0, -kG), cs);
    CollisionGeometry bed;
    bed.kind = CollisionGeometry::Kind::Box;
    bed.size = Vec3(4 * S, 1 * S, 0.2 * S);
    bed.center = Vec3(0, 0, -0.1 * S);  // top at z = 0
    ContactMaterial m{0.6, 0.8, 0.3};
    w.add_fixed(bed, m);
    const double a = 0.01 * S, rho = 2015;
    RigidBodySpec s;
    s.mass = rho * a * a * a;
    s.inertia = Eigen::Matrix3d::Identity() * s.mass * a * a / 6;
    s.center = Vec3(0, 0, 0.5 * a + 0.002 * S);
    s.linear_velocity = Vec3(0.3 * std::sqrt(S), 0, 0);
    s.shape.kind = CollisionGeometry::Kind::Box;
    s.shape.size = Vec3(a, a, a);
    s.shape.center = s.center;
    s.material = m;
    if (planar) {
        s.translation_dof = Vec3(1, 0, 1);
        s.rotation_dof = Vec3(0, 1, 0);
    }
    const int b = w.add_body(s);
    FroudeSlide out;
    for (int i = 0; i < 150000; ++i) {  // 1.5 s of scale-1 time
        w.step(dt, {}, {});
        out.x.push_back((w.state(b).center.x() - s.center.x()) / S);
    }
    out.final_speed = w.state(b).linear_velocity.norm() / std::sqrt(S);
    return out;
}
}  // namespace

class FroudeScaledContact : public ::testing::TestWithParam<bool> {};

TEST_P(FroudeScaledContact, ABlockSlidesTheSameScaledDistanceAtScale20) {
    const FroudeSlide s1 = slide_at_scale(1, GetParam());
    const FroudeSlide s20 = slide_at_scale(20, GetParam());
    const double length = s1.x.back();
    // It flies 2 mm (t_f = sqrt(2 * 0.002 / g) = 20.2 ms) at 0.3 m/s, then friction only
    // slows it: it travels at least v0 t_f = 6.06 mm and at most that plus Coulomb's
    // stopping distance v0^2 / (2 mu_k g) = 7.6 mm; and it stops.
    const double v0 = 0.3, flight = v0 * std::sqrt(2 * 0.002 / kG);
    EXPECT_GT(length, flight);
    EXPECT_LT(length, flight + v0 * v0 / (2 * 0.6 * kG));
    EXPECT_LT(s1.final_speed, 1e-3);
    EXPECT_LT(s20.final_speed, 1e-3);
    double worst = 0;
    for (std::size_t i = 0; i < s1.x.size(); ++i) worst = std::max(worst, std::abs(s20.x[i] - s1.x[i]));
    RecordProperty("worst_scaled_difference_over_length", std::to_string(worst / length));
    EXPECT_LT(worst, 1e-4 * length) << "slide " << length << " m";
}

INSTANTIATE_TEST_SUITE_P(ThreeDAndPlanar, FroudeScaledContact, ::testing::Values(false, true));
