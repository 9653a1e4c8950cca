// The piston_solitary wavemaker as a PoseDriver: pose and velocity from the Goring
// trajectory, its place in make_drivers (wins over an mvnull objreal, conflicts with a real
// motion), several waves (startcoef), and the piston moving the particles of a Simulation.
#include "surge/core/errors.hpp"
#include "surge/solver/waves/motion.hpp"
#include "surge/solver/waves/piston_driver.hpp"
#include "surge/solver/simulation.hpp"
#include "test_cases.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace surge;
using namespace surge::solver;

namespace {
PistonSolitary study_piston() {
    PistonSolitary p;
    p.mkbound = 10;
    p.theory = 2;
    p.start = 0.2;
    p.depth = 0.05;
    p.waveheight = 0.025;
    p.pistondir = Vec3(1, 0, 0);
    return p;
}

SolitaryPaddle study_paddle(double H = 0.025) {
    SolitaryWaveParams w;
    w.depth = 0.05;
    w.height = H;
    w.gravity = 9.81;
    return SolitaryPaddle(w);
}

CaseModel model_with_piston() {
    CaseModel m;
    m.dim = 2;
    m.pistons.push_back(study_piston());
    MotionGroup g;
    g.ref = 10;
    g.mkbounds = {10};
    MotionSegment s;
    s.kind = "mvnull";
    g.segments = {s};
    m.motions.push_back(g);
    return m;
}
}  // namespace

TEST(PistonDriver, PoseIsTrajectoryAlongDirectionAfterStart) {
    PistonSolitary p = study_piston();
    p.pistondir = Vec3(3, 4, 0);   // normalised by the driver: (0.6, 0.8, 0)
    PistonSolitaryDriver d(p, 9.81, {21});
    const SolitaryPaddle ref = study_paddle();
    for (double t : {0.0, 0.2, 0.3, 0.45, 0.6, 2.0}) {
        const RigidPose q = d.pose(t);
        const double x = ref.displacement(t - 0.2), v = ref.velocity(t - 0.2);
        EXPECT_NEAR((q.trans - x * Vec3(0.6, 0.8, 0)).norm(), 0, 1e-15) << t;
        EXPECT_NEAR((q.lin_vel - v * Vec3(0.6, 0.8, 0)).norm(), 0, 1e-15) << t;
        EXPECT_EQ(q.ang_vel.norm(), 0);
        EXPECT_TRUE(q.rot.isIdentity());
    }
    // At rest before start, moving during the motion, stopped at the stroke after it.
    EXPECT_EQ(d.pose(0.1).trans.norm(), 0);
    EXPECT_GT(d.velocity(0.2 + ref.duration() / 2), 0.2);
    EXPECT_NEAR(d.displacement(10), ref.displacement(ref.duration()), 1e-15);
    EXPECT_EQ(d.velocity(10), 0);
    EXPECT_NEAR(d.end_time(), 0.2 + ref.duration(), 1e-15);
}

TEST(PistonDriver, SeveralWavesStartAfterStartcoefDurationsAndAdd) {
    PistonSolitary p = study_piston();
    p.start = 0;
    p.extra_waves = {{1.0, 0.01}, {0.5, 0.02}};   // wave 2 after wave 1; wave 3 overlaps 2
    PistonSolitaryDriver d(p, 9.81, {21});
    const SolitaryPaddle w1 = study_paddle(0.025), w2 = study_paddle(0.01), w3 = study_paddle(0.02);
    ASSERT_EQ(d.waves().size(), 3u);
    EXPECT_NEAR(d.waves()[1].start, w1.duration(), 1e-15);
    EXPECT_NEAR(d.waves()[2].start, w1.duration() + 0.5 * w2.duration(), 1e-15);
    // During the overlap the paddle velocities add; at the end the strokes add.
    const double t = d.waves()[2].start + 0.25 * w2.duration();
    EXPECT_NEAR(d.velocity(t), w2.velocity(t - d.waves()[1].start) + w3.velocity(t - d.waves()[2].start),
                1e-15);
    EXPECT_GT(w2.velocity(t - d.waves()[1].start), 0.01);
    EXPECT_GT(w3.velocity(t - d.waves()[2].start), 0.01);
    EXPECT_NEAR(d.displacement(100), w1.displacement(1e9) + w2.displacement(1e9) + w3.displacement(1e9),
                1e-14);
    // Theoretical elevation: the crest of wave 1 passes d at (k lambda + k d)/(k c).
    const double dd = 0.5, tc = (w1.klambda() + w1.k() * dd) / (w1.k() * w1.celerity());
    EXPECT_NEAR(d.elevation(tc, dd), 0.025 + w2.elevation(tc - d.waves()[1].start, dd) +
                                         w3.elevation(tc - d.waves()[2].start, dd), 1e-15);
    EXPECT_NEAR(w1.elevation(tc, dd), 0.025, 1e-15);
}

TEST(PistonDriver, RejectsBadInput) {
    PistonSolitary p = study_piston();
    p.depth = 0;
    EXPECT_THROW(PistonSolitaryDriver(p, 9.81, {}), RunError);
    p = study_piston();
    p.pistondir = Vec3(0, 0, 0);
    EXPECT_THROW(PistonSolitaryDriver(p, 9.81, {}), RunError);
    p = study_piston();
    p.extra_waves = {{0.0, 0.01}};
    EXPECT_THROW(PistonSolitaryDriver(p, 9.81, {}), RunError);
}

TEST(PistonDriver, MakeDriversPistonWinsOverMvnullObjreal) {
    CaseModel m = model_with_piston();
    m.motions[0].mkbounds = {10, 12};   // the objreal also holds a plain mvnull group, mk 12
    const auto drivers = make_drivers(m);
    ASSERT_EQ(drivers.size(), 2u);
    EXPECT_EQ(drivers[0]->name(), "piston_solitary mkbound=10");
    EXPECT_EQ(drivers[0]->mks(), std::vector<int>{m.mkboundfirst + 10});
    EXPECT_EQ(drivers[1]->mks(), std::vector<int>{m.mkboundfirst + 12});
    EXPECT_GT(drivers[0]->pose(0.2 + study_paddle().duration() / 2).lin_vel.x(), 0.2);
}

TEST(PistonDriver, MakeDriversRejectsPistonWithARealMotion) {
    CaseModel m = model_with_piston();
    m.motions[0].segments[0].kind = "mvrect";
    m.motions[0].segments[0].velocity = Vec3(0.1, 0, 0);
    try {
        make_drivers(m);
        FAIL() << "expected a RunError";
    } catch (const RunError& e) {
        EXPECT_NE(std::string(e.what()).find("mkbound 10"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("mvrect"), std::string::npos) << e.what();
    }
}

TEST(PistonDriver, FaceOfThePistonFromItsParticles) {
    CaseModel m = model_with_piston();
    m.dp = 0.01;
    const int mk = m.mkboundfirst + 10;
    for (int i = 0; i < 3; ++i)
        m.particles.push_back(i, Vec3(0.5 + 0.01 * i, 0, 0.02), Vec3::Zero(), 1000, 0.1,
                              ParticleType::Moving, std::uint16_t(mk), Vec3::Zero());
    EXPECT_NEAR(piston_face_position(m, m.pistons[0]), 0.52 + 0.005, 1e-12);
    m.pistons[0].mkbound = 3;
    EXPECT_THROW(piston_face_position(m, m.pistons[0]), RunError);
}

// The solver places the piston's particles at r0 + X(t) dir with velocity dX/dt dir at every
// step (the driver's pose, docs/design.md §3), while the fluid in front of it is pushed.
TEST(PistonDriver, MovesItsParticlesInASimulation) {
    CaseModel m = test::still_tank_2d(0.3, 0.05, 0.005, 2);
    const int mk = m.mkboundfirst + 10;
    // A 3-layer piston inside the tank at the left end of the water: fluid from x = 0.02.
    std::vector<std::size_t> keep;
    ParticleArrays kept;
    std::uint32_t next_id = 0;
    for (std::size_t i = 0; i < m.particles.size(); ++i) {
        const Vec3 r = m.particles.position(i);
        if (m.particles.type[i] == ParticleType::Fluid && r.x() < 0.02) continue;
        kept.push_back(next_id++, r, m.particles.velocity(i), m.particles.rho[i],
                       m.particles.mass[i], m.particles.type[i], m.particles.mk[i],
                       m.particles.normal_of(i));
    }
    std::vector<Vec3> r0;
    for (int i = 0; i < 3; ++i)
        for (int k = 0; k < 14; ++k) {
            const Vec3 r(0.0025 + 0.005 * i, 0, 0.0025 + 0.005 * k);
            kept.push_back(next_id++, r, Vec3::Zero(), 1000, float(m.constants.massbound),
                           ParticleType::Moving, std::uint16_t(mk),
                           i == 2 ? Vec3(0.0025, 0, 0) : Vec3::Zero());
            r0.push_back(r);
        }
    m.particles = kept;
    m.mks.push_back({mk, 10, ParticleType::Moving, r0.size()});
    PistonSolitary p = study_piston();
    p.start = -0.3;   // already mid-stroke at t = 0, so that a few steps move it visibly
    p.depth = 0.05;
    m.pistons = {p};
    auto sim = Simulation::create(m);
    for (int s = 0; s < 30; ++s) sim->advance();
    const Snapshot snap = sim->snapshot();
    const PistonSolitaryDriver d(p, 9.81, {mk});
    const double x = d.displacement(snap.time), v = d.velocity(snap.time);
    ASSERT_GT(x - d.displacement(0), 1e-4) << "the piston should have moved in " << snap.time << " s";
    std::size_t seen = 0;
    for (std::size_t j = 0; j < snap.size(); ++j) {
        if (snap.type[j] != ParticleType::Moving) continue;
        const Vec3& a = r0[snap.id[j] - (next_id - r0.size())];
        EXPECT_NEAR(snap.pos[3 * j] - a.x(), x, 1e-12);
        EXPECT_NEAR(snap.pos[3 * j + 2], a.z(), 1e-12);
        EXPECT_NEAR(snap.vel[3 * j], v, 1e-6);
        ++seen;
    }
    EXPECT_EQ(seen, r0.size());
}
