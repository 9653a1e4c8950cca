// FloatingSystem and the collision shapes built from the case (issue 5, steps 1-2 without
// fluid): shapes at the real surface, bodies resting on the bed within the allowed overlap,
// 2-D degrees of freedom, FtPause, exact restarts, fluid force/torque as ODE input.
#include "surge/core/errors.hpp"
#include "surge/solver/bodies/floating_geometry.hpp"
#include "surge/solver/bodies/floating_system.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace surge;
using namespace surge::solver;

namespace {

SolidGeometry cube_mesh(double half, int mk) {
    SolidGeometry s;
    s.mk = mk;
    s.kind = "mesh";
    for (int i = 0; i < 8; ++i)
        for (int k = 0; k < 3; ++k) s.vertices.push_back(((i >> k) & 1) ? half : -half);
    // Outward triangles of the 6 faces (vertex i has bit k set when coordinate k is +).
    const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    for (const auto& t : f) s.triangles.insert(s.triangles.end(), {t[0], t[1], t[2]});
    return s;
}

// A floor (fixed box, mk 11, top drawn at z = 0) and one floating cube (mk 12) of drawn
// side a (real side a + dp) whose real bottom starts `gap` above the real floor top.
CaseModel block_on_floor(int dim, double dp, double a, double gap, double density) {
    CaseModel m;
    m.dim = dim;
    m.dp = dp;
    m.constants.gravity = Vec3(0, 0, -9.81);
    m.contact.distancedp = 0.5;
    m.mks = {{11, 0, ParticleType::Fixed, 10}, {12, 1, ParticleType::Floating, 10}};
    SolidGeometry floor;
    floor.mk = 11;
    floor.center = Vec3(0, 0, -0.05);
    floor.size = Vec3(2, 2, 0.1);
    m.solids.push_back(floor);
    const double real = a + dp;
    SolidGeometry body;
    body.mk = 12;
    body.center = Vec3(0, 0, dp / 2 + gap + real / 2);
    body.size = Vec3(a, dim == 2 ? 2.0 : a, a);
    m.solids.push_back(body);
    FloatingBody f;
    f.mkbound = 1;
    f.mass = density * std::pow(real, dim);
    f.center = body.center;
    const double I = f.mass * real * real / 6;  // cube/square about its centre
    f.inertia = Eigen::Vector3d(I, I, I).asDiagonal();
    f.kfric = 0.6;
    m.floatings.push_back(f);
    m.contact.materials.push_back({0, 0.6, -1, 0});
    return m;
}

void run(FloatingSystem& s, int steps, double dt, double& t, const std::vector<Vec3>& f = {},
         const std::vector<Vec3>& tq = {}) {
    for (int i = 0; i < steps; ++i) {
        s.begin_step();
        s.advance(t, 0.5 * dt, f, tq);  // predictor, then corrector from the same start
        s.advance(t, dt, f, tq);
        t += dt;
    }
}

}  // namespace

TEST(FloatingGeometry, MeshOffsetMovesEveryFaceByR) {
    const double r = 0.01;
    for (bool flip : {false, true}) {
        SolidGeometry s = cube_mesh(0.5, 11);
        if (flip)  // inward-oriented input must still grow outward
            for (std::size_t t = 0; t < s.triangles.size(); t += 3) std::swap(s.triangles[t + 1], s.triangles[t + 2]);
        const CollisionGeometry g = offset_mesh(s, r);
        for (double v : g.vertices) EXPECT_NEAR(std::fabs(v), 0.5 + r, 1e-12);
    }
    SolidGeometry b;
    b.size = Vec3(1, 2, 3);
    EXPECT_TRUE(grown_box(b, r).size.isApprox(Vec3(1.02, 2.02, 3.02)));
    b.kind = "cone";
    EXPECT_THROW(collision_shape(b, r), RunError);
}

TEST(FloatingSystem, BlockRestsOnTheRealFloorWithinTheAllowedOverlap) {
    // Real floor top at dp/2; the block's real bottom must end between dp/2 - distancedp*dp
    // (ODE leaves overlap up to the surface layer uncorrected) and dp/2.
    const double dp = 0.002, a = 0.02;
    CaseModel m = block_on_floor(3, dp, a, 0.003, 2015);
    FloatingSystem s(m);
    double t = 0;
    run(s, 4000, 1e-4, t);
    const double bottom = s.center(0).z() - (a + dp) / 2;
    EXPECT_LE(bottom, dp / 2 + 1e-6);
    EXPECT_GE(bottom, dp / 2 - 0.5 * dp - 1e-4);
    const auto rec = s.records();
    ASSERT_EQ(rec.size(), 1u);
    EXPECT_LT(rec[0].lin_vel.norm(), 1e-3);
    // At rest the contact carries the weight.
    EXPECT_NEAR(rec[0].contact_force.z(), m.floatings[0].mass * 9.81, 0.02 * m.floatings[0].mass * 9.81);
}

TEST(FloatingSystem, TwoDimensionalBodiesStayInTheXZPlane) {
    CaseModel m = block_on_floor(2, 0.002, 0.02, 0.01, 500);
    m.floatings[0].linvelini = Vec3(0.1, 0.3, 0);
    m.floatings[0].angvelini = Vec3(1, 2, 3);
    FloatingSystem s(m);
    double t = 0;
    // A torque about x and z must do nothing; about y it turns the body.
    run(s, 100, 1e-4, t, {Vec3(0, 5, 0)}, {Vec3(1, 0, 1)});
    const auto r = s.records()[0];
    EXPECT_NEAR(r.center.y(), 0.0, 1e-12);
    EXPECT_NEAR(r.ang_vel.x(), 0, 1e-12);
    EXPECT_NEAR(r.ang_vel.z(), 0, 1e-12);
    EXPECT_NEAR(r.orientation.x(), 0, 1e-12);
    EXPECT_NEAR(r.orientation.z(), 0, 1e-12);
    EXPECT_NEAR(r.ang_vel.y(), 2, 1e-9);  // free flight: w_y unchanged
}

TEST(FloatingSystem, FluidForceAndTorqueDriveTheBody) {
    // Free body (starts 0.1 m above the floor): F = m g up cancels gravity, and a torque T
    // about y gives w_y = T t / I_yy exactly (rigid body, no contact).
    CaseModel m = block_on_floor(2, 0.002, 0.02, 0.1, 1000);
    const double mass = m.floatings[0].mass, Iyy = m.floatings[0].inertia(1, 1);
    FloatingSystem s(m);
    const Vec3 c0 = s.center(0);
    double t = 0;
    const double T = 1e-3;
    run(s, 200, 1e-4, t, {Vec3(0, 0, mass * 9.81)}, {Vec3(0, T, 0)});
    EXPECT_NEAR((s.center(0) - c0).norm(), 0, 1e-12);
    EXPECT_NEAR(s.records()[0].ang_vel.y(), T * t / Iyy, 1e-9 * T * t / Iyy + 1e-12);
    // Particles follow rigidly: the centre maps to the centre; velocity there is v_c.
    const RigidPose p = s.pose(0);
    EXPECT_NEAR((p.position(c0) - s.center(0)).norm(), 0, 1e-12);
    EXPECT_NEAR((p.velocity(s.center(0)) - s.records()[0].lin_vel).norm(), 0, 1e-12);
}

// casedef/floatings/floating linearforce, angularforce: a force and a torque the case adds to
// the fluid's. A free body (0.1 m above the floor) under F = m g up and an external force
// F_x and torque T_y: v_x = F_x t / m and w_y = T_y t / I_yy, as from the fluid itself.
TEST(FloatingSystem, ExternalForceAndTorqueAddToTheFluids) {
    CaseModel m = block_on_floor(3, 0.002, 0.02, 0.1, 1000);
    const double mass = m.floatings[0].mass, Iyy = m.floatings[0].inertia(1, 1);
    const double Fx = 0.02, Ty = 1e-4;
    m.floatings[0].linearforce.time = {0};
    m.floatings[0].linearforce.value = {Vec3(Fx, std::nan(""), 0)};   // none counts as no force
    m.floatings[0].angularforce.time = {0};
    m.floatings[0].angularforce.value = {Vec3(0, Ty, 0)};
    FloatingSystem s(m);
    const Vec3 c0 = s.center(0);
    double t = 0;
    run(s, 200, 1e-4, t, {Vec3(0, 0, mass * 9.81)}, {Vec3(0, 0, 0)});
    const auto r = s.records()[0];
    EXPECT_NEAR(r.lin_vel.x(), Fx * t / mass, 1e-9 * Fx * t / mass);
    EXPECT_NEAR(r.lin_vel.y(), 0, 1e-15);
    EXPECT_NEAR(r.ang_vel.y(), Ty * t / Iyy, 1e-9 * Ty * t / Iyy);
    // x = a t^2 / 2 to within the integrator's one step, a h t.
    EXPECT_NEAR(s.center(0).x() - c0.x(), 0.5 * Fx / mass * t * t, Fx / mass * 1e-4 * t);
    EXPECT_EQ(r.fluid_force.x(), 0.0);   // floating.csv's fluid force is the fluid's alone
}

// casedef/floatings/floating linearvel, angularvel: the given components replace what the
// forces give. A block on the floor pushed along x at 0.1 m/s with its rotation imposed as
// none about x and z and 0 about y: it slides exactly v t, does not turn, and z, left free,
// still rests on the floor (the contact carries its weight).
TEST(FloatingSystem, ImposedVelocityComponentsMoveTheBodyAndTheOthersStayFree) {
    const double dp = 0.002, a = 0.02;
    CaseModel m = block_on_floor(3, dp, a, 0.0, 2015);
    const double none = std::nan("");
    m.floatings[0].linearvel.time = {0};
    m.floatings[0].linearvel.value = {Vec3(0.1, 0, none)};
    m.floatings[0].angularvel.time = {0};
    m.floatings[0].angularvel.value = {Vec3(none, 0, none)};
    FloatingSystem s(m);
    const Vec3 c0 = s.center(0);
    double t = 0;
    run(s, 2000, 1e-4, t);
    const auto r = s.records()[0];
    EXPECT_NEAR(s.center(0).x() - c0.x(), 0.1 * t, 1e-12);
    EXPECT_EQ(r.lin_vel.x(), 0.1);
    EXPECT_EQ(s.center(0).y(), c0.y());
    EXPECT_EQ(r.ang_vel.y(), 0.0);
    const double bottom = s.center(0).z() - (a + dp) / 2;
    EXPECT_LE(bottom, dp / 2 + 1e-6);
    EXPECT_GE(bottom, dp / 2 - 0.5 * dp - 1e-4);
    EXPECT_NEAR(r.contact_force.z(), m.floatings[0].mass * 9.81, 0.02 * m.floatings[0].mass * 9.81);
}

// An imposed angular velocity in 2-D, from GenCase's template's style of list (a jump at a
// repeated time): 0 to 2 rad/s over 0.1 s, then 1 rad/s. The body turns by the list's
// integral, to within one step of the ramp, h w_max, and its velocity is the list's.
TEST(FloatingSystem, ImposedAngularVelocityFollowsTheListWithItsJump) {
    CaseModel m = block_on_floor(2, 0.002, 0.02, 0.5, 1000);   // it falls 0.11 m in 0.15 s
    const double none = std::nan("");
    m.floatings[0].angularvel.time = {0, 0.1, 0.1};
    m.floatings[0].angularvel.value = {Vec3(none, 0, none), Vec3(none, 2, none), Vec3(none, 1, none)};
    FloatingSystem s(m);
    double t = 0;
    const double h = 1e-4;
    run(s, 1500, h, t);   // to 0.15 s
    const auto r = s.records()[0];
    EXPECT_EQ(r.ang_vel.y(), 1.0);
    const double turned = 0.5 * 2 * 0.1 + 1 * (t - 0.1);   // rad
    const double angle = 2 * std::atan2(r.orientation.y(), r.orientation.w());
    EXPECT_NEAR(angle, turned, 2 * h);
    // Gravity is not imposed: the body falls freely meanwhile.
    EXPECT_NEAR(r.lin_vel.z(), -9.81 * t, 1e-9);
}

TEST(FloatingSystem, FtPauseHoldsTheBodies) {
    CaseModel m = block_on_floor(3, 0.002, 0.02, 0.05, 2015);
    m.parameters.ft_pause = 0.01;
    FloatingSystem s(m);
    const Vec3 c0 = s.center(0);
    double t = 0;
    run(s, 100, 1e-4, t);  // t = 0.01: still held
    EXPECT_EQ(s.center(0), c0);
    run(s, 100, 1e-4, t);  // then it falls: ~ g (0.01 s)^2 / 2 = 0.49 mm
    EXPECT_NEAR(c0.z() - s.center(0).z(), 0.5 * 9.81 * 0.01 * 0.01, 1e-5);
}

TEST(FloatingSystem, RestartIsBitIdentical) {
    CaseModel m = block_on_floor(3, 0.002, 0.02, 0.002, 2015);
    m.floatings[0].linvelini = Vec3(0.2, 0.05, 0);
    m.floatings[0].angvelini = Vec3(0.5, 1, 2);
    FloatingSystem a(m), b(m);
    double ta = 0;
    run(a, 300, 1e-4, ta, {Vec3(0.01, 0, 0)}, {Vec3(0, 1e-5, 0)});
    const std::vector<double> saved = a.save();
    double tb = ta;
    b.load(saved);
    run(a, 300, 1e-4, ta, {Vec3(0.01, 0, 0)}, {Vec3(0, 1e-5, 0)});
    run(b, 300, 1e-4, tb, {Vec3(0.01, 0, 0)}, {Vec3(0, 1e-5, 0)});
    EXPECT_EQ(a.save(), b.save());
    EXPECT_THROW(b.load(std::vector<double>(3, 0.0)), RunError);
}

TEST(FloatingSystem, MaterialsAndBadInputs) {
    CaseModel m = block_on_floor(3, 0.002, 0.02, 0.01, 2015);
    EXPECT_DOUBLE_EQ(fixed_material_of(m, 11).kfric, 0.6);
    EXPECT_DOUBLE_EQ(contact_settings_of(m).allowed_overlap, 0.001);
    CaseModel two = m;
    two.solids.push_back(two.solids.back());
    EXPECT_THROW(FloatingSystem{two}, RunError);   // two solids for one body
    CaseModel none = m;
    none.solids.pop_back();
    none.floatings[0].shape = "mesh";
    EXPECT_THROW(FloatingSystem{none}, RunError);  // no collision shape
}
