// Regular-wave piston (execution/special/wavepaddles/piston): dispersion relation, the
// Biesel transfer function against its other textbook form, the paddle velocity against the
// derivative of its displacement, ramp, start, duration, gain and phase, and the
// second-order target wave keeping its height, and Madsen's second-order stroke by hand.
#include "surge/core/errors.hpp"
#include "surge/solver/waves/motion.hpp"
#include "surge/solver/waves/piston_regular.hpp"
#include "surge/solver/waves/regular_paddle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace surge::solver;

namespace {
RegularWaveParams wave(double depth = 0.1, double period = 0.64, double height = 0.04) {
    RegularWaveParams p;
    p.depth = depth;
    p.period = period;
    p.height = height;
    return p;
}
}  // namespace

TEST(RegularPaddle, WavenumberSolvesTheDispersionRelation) {
    // Shallow (kd ~ 0.1), intermediate and deep (kd ~ 10) water.
    for (double period : {20.0, 2.0, 0.64, 0.2}) {
        const double w = 2 * M_PI / period, d = 0.1, g = 9.81;
        const double k = dispersion_wavenumber(w, d, g);
        EXPECT_NEAR(g * k * std::tanh(k * d), w * w, 1e-12 * w * w) << "T = " << period;
    }
}

TEST(RegularPaddle, TransferFunctionIsBiesels) {
    // Dean & Dalrymple (1991) eq. 6.23 writes it H/S = 2 (cosh 2kd - 1) / (sinh 2kd + 2kd).
    for (double period : {20.0, 2.0, 0.64, 0.2}) {
        const RegularPaddle p(wave(0.1, period));
        const double kd = p.k() * 0.1;
        const double dd = 2 * (std::cosh(2 * kd) - 1) / (std::sinh(2 * kd) + 2 * kd);
        EXPECT_NEAR(p.transfer(), dd, 1e-12) << "T = " << period;
        EXPECT_NEAR(p.first_amplitude(), 0.5 * 0.04 / dd, 1e-12);
    }
    // The limits: H/S -> kd in shallow water, -> 2 in deep water.
    const RegularPaddle shallow(wave(0.1, 200.0));
    EXPECT_NEAR(shallow.transfer() / (shallow.k() * 0.1), 1.0, 1e-4);
    const RegularPaddle deep(wave(1.0, 0.5));
    EXPECT_NEAR(deep.transfer(), 2.0, 1e-6);
}

TEST(RegularPaddle, VelocityIsTheRateOfTheDisplacement) {
    RegularWaveParams w = wave();
    w.order = 2;
    w.ramp_periods = 2;
    w.start = 0.3;
    w.phase = 0.4 * M_PI;
    w.gain = 1.1;
    const RegularPaddle p(w);
    const double h = 1e-6;
    // In the ramp, after it; central differences are exact to O(h^2 X''') ~ 1e-12 m/s.
    for (double t : {0.35, 0.7, 1.2, 1.5, 2.9, 4.1}) {
        const double fd = (p.displacement(t + h) - p.displacement(t - h)) / (2 * h);
        EXPECT_NEAR(p.velocity(t), fd, 1e-7) << "t = " << t;
    }
}

TEST(RegularPaddle, StartRampDurationGainAndPhase) {
    RegularWaveParams w = wave();
    w.start = 0.5;
    w.ramp_periods = 3;
    w.duration = 5.0;
    w.phase = 0.5 * M_PI;   // X = a1 sin(w tau + pi/2) = a1 cos(w tau)
    const RegularPaddle p(w);
    const double a1 = p.first_amplitude(), T = w.period;
    EXPECT_EQ(p.displacement(0.2), 0.0);
    EXPECT_EQ(p.velocity(0.2), 0.0);
    // One and a half periods into a three-period ramp: half the gain, cos(3 pi) = -1.
    EXPECT_NEAR(p.displacement(0.5 + 1.5 * T), -0.5 * a1, 1e-12);
    EXPECT_NEAR(p.displacement(0.5 + 4 * T), a1, 1e-12);
    // After the motion the paddle stays where it was at start + duration.
    EXPECT_NEAR(p.displacement(7.0), p.displacement(5.5), 1e-15);
    EXPECT_EQ(p.velocity(7.0), 0.0);
    // gainstroke scales the whole displacement.
    RegularWaveParams g = w;
    g.gain = 0.7;
    EXPECT_NEAR(RegularPaddle(g).displacement(3.3), 0.7 * p.displacement(3.3), 1e-15);
    // First order has no second harmonic.
    EXPECT_EQ(p.second_amplitude(), 0.0);
}

TEST(RegularPaddle, SecondOrderTargetKeepsTheHeightAndRaisesTheCrest) {
    RegularWaveParams w = wave();
    w.order = 2;
    const RegularPaddle p(w);
    double lo = 1e9, hi = -1e9;
    for (int i = 0; i < 4000; ++i) {
        const double eta = p.elevation(i * w.period / 4000, 0.7);
        lo = std::min(lo, eta);
        hi = std::max(hi, eta);
    }
    EXPECT_NEAR(hi - lo, w.height, 1e-6 * w.height);
    // Stokes: the crest is higher than H/2 by the bound harmonic's amplitude, k H^2/16 x
    // cosh(kd)(2 + cosh 2kd)/sinh^3(kd).
    const double kd = p.k() * w.depth;
    const double a2 = p.k() * w.height * w.height / 16 * std::cosh(kd) * (2 + std::cosh(2 * kd)) /
                      std::pow(std::sinh(kd), 3);
    EXPECT_NEAR(hi, 0.5 * w.height + a2, 1e-6 * w.height);
    EXPECT_GT(a2, 0.05 * w.height);   // this wave is nonlinear enough for the order to matter
}

// Madsen's (1971) second-order stroke, X2 = H^2 / (32 d) (3 cosh(kd) / sinh^3(kd) - 2 / m1)
// sin(2 w t + 2 phi), by hand at kd = 0.5 (d = 0.1 m, H = 0.04 m, so w^2 = g k tanh(kd) gives
// T = 1.3197277 s): sinh 0.5 = 0.521095, cosh 0.5 = 1.127626, m1 = 2 sinh^2 / (sinh cosh +
// kd) = 0.499338, S/2 = H / (2 m1) = 0.0400530 m, X2 = 0.0005 (23.9076 - 4.00530) =
// 0.00995112 m: a quarter of the first-order stroke, the band where the order matters. The
// displacement carries it in phase with sin(2 w t); near kd = 1.16 it changes sign
// (+0.0248 at kd = 1.15, -0.0123 at 1.16 for the bracket), which is why the validation
// cases at kd ~ 1.18 cannot tell the orders apart.
TEST(RegularPaddle, SecondOrderStrokeIsMadsens) {
    RegularWaveParams w = wave(0.1, 1.3197276504, 0.04);
    w.order = 2;
    const RegularPaddle p(w);
    EXPECT_NEAR(p.k() * w.depth, 0.5, 1e-9);
    EXPECT_NEAR(p.first_amplitude(), 0.0400530060, 1e-9);
    EXPECT_NEAR(p.second_amplitude(), 0.0099511183, 1e-9);
    const double om = 2 * M_PI / w.period;
    for (double t : {0.13, 0.61, 1.07, 2.9})
        EXPECT_NEAR(p.displacement(t), 0.0400530060 * std::sin(om * t) + 0.0099511183 * std::sin(2 * om * t), 1e-9)
            << "t = " << t;
    // The sign change between kd = 1.15 and 1.16.
    auto bracket_sign = [](double kd) {
        RegularWaveParams v = wave(0.1, 2 * M_PI / std::sqrt(9.81 * kd / 0.1 * std::tanh(kd)), 0.04);
        v.order = 2;
        return RegularPaddle(v).second_amplitude();
    };
    EXPECT_GT(bracket_sign(1.15), 0.0);
    EXPECT_LT(bracket_sign(1.16), 0.0);
}

TEST(RegularPaddle, RefusesNonPhysicalWaves) {
    RegularWaveParams w = wave();
    w.period = 0;
    EXPECT_THROW(RegularPaddle{w}, std::invalid_argument);
    w = wave();
    w.order = 3;
    EXPECT_THROW(RegularPaddle{w}, std::invalid_argument);
    w = wave();
    w.ramp_periods = -1;
    EXPECT_THROW(RegularPaddle{w}, std::invalid_argument);
}

// In make_drivers the piston drives its mkbound (over an mvnull objreal) along pistondir,
// and one mkbound cannot have two wavemakers.
TEST(PistonRegularDriver, MovesAlongPistondirAndConflictsWithASecondPiston) {
    surge::CaseModel m;
    m.dim = 2;
    surge::PistonRegular p;
    p.mkbound = 10;
    p.depth = 0.1;
    p.waveheight = 0.04;
    p.waveperiod = 0.64;
    p.ramp = 1;
    p.pistondir = surge::Vec3(0.6, 0, 0.8);
    m.regular_pistons.push_back(p);
    surge::MotionGroup g;
    g.ref = 10;
    g.mkbounds = {10};
    surge::MotionSegment s;
    s.kind = "mvnull";
    g.segments = {s};
    m.motions.push_back(g);
    const auto drivers = make_drivers(m);
    ASSERT_EQ(drivers.size(), 1u);
    const RegularPaddle paddle = regular_paddle(p, 9.81);
    const RigidPose pose = drivers[0]->pose(0.9);
    EXPECT_LE((pose.trans - paddle.displacement(0.9) * p.pistondir).norm(), 1e-15);
    EXPECT_LE((pose.lin_vel - paddle.velocity(0.9) * p.pistondir).norm(), 1e-15);
    EXPECT_NE(paddle.displacement(0.9), 0.0);
    surge::PistonSolitary sol;
    sol.mkbound = 10;
    sol.depth = 0.1;
    sol.waveheight = 0.02;
    m.pistons.push_back(sol);
    EXPECT_THROW(make_drivers(m), surge::RunError);
}
