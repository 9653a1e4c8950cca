// Flap wavemakers (execution/special/wavepaddles/flap, flap_spectrum): the transfer function
// against a quadrature of the general wavemaker integral it comes from and against Dean &
// Dalrymple's closed form, its limits, and the driver turning the paddle about its hinge so
// that the still-water point is at X(t).
#include "surge/core/errors.hpp"
#include "surge/solver/waves/flap_driver.hpp"
#include "surge/solver/waves/motion.hpp"
#include "surge/solver/waves/paddle_transfer.hpp"
#include "surge/solver/waves/piston_regular.hpp"
#include "surge/solver/waves/piston_spectrum.hpp"
#include "surge/solver/waves/regular_paddle.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace surge::solver;

namespace {
// 4 sinh(kd) / (sinh 2kd + 2kd) k int_{-d}^0 f(z) cosh(k(d + z)) dz for the flap's profile
// f = max(z + l, 0) / l, l = d - a, by composite Simpson over 20000 intervals (the integrand
// has a kink at the hinge; the intervals are split there so that Simpson stays O(h^4)).
double transfer_by_quadrature(double k, double d, double a) {
    const double l = d - a;
    auto f = [&](double z) { return std::max(z + l, 0.0) / l * std::cosh(k * (d + z)); };
    auto simpson = [&](double lo, double hi) {
        const int n = 20000;
        const double h = (hi - lo) / n;
        double s = f(lo) + f(hi);
        for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * f(lo + i * h);
        return s * h / 3;
    };
    const double lo = std::max(-l, -d);
    const double integral = simpson(lo, 0.0);
    return 4 * std::sinh(k * d) / (std::sinh(2 * k * d) + 2 * k * d) * k * integral;
}
}  // namespace

TEST(FlapTransfer, IsTheWavemakerIntegralOfTheFlapProfile) {
    // Shallow to deep water; hinge on the bed, above it and below it.
    for (double kd : {0.05, 0.5, 1.18, 3.0}) {
        for (double a_over_d : {0.0, 0.3, -0.5}) {
            const double d = 0.148, k = kd / d, a = a_over_d * d;
            EXPECT_NEAR(flap_transfer(k, d, a), transfer_by_quadrature(k, d, a), 1e-9)
                << "kd " << kd << ", hinge " << a_over_d << " d";
        }
    }
}

TEST(FlapTransfer, IsDeanAndDalrymplesOnTheBedAndTendsToThePiston) {
    for (double kd : {0.05, 0.5, 1.18, 3.0}) {
        // Dean & Dalrymple (1991) eq. 6.24: H/S = 4 sinh(kd)/kd (kd sinh kd - cosh kd + 1) / (sinh 2kd + 2kd).
        const double dd = 4 * std::sinh(kd) / kd * (kd * std::sinh(kd) - std::cosh(kd) + 1) / (std::sinh(2 * kd) + 2 * kd);
        EXPECT_NEAR(flap_transfer(kd, 1.0, 0.0), dd, 1e-12) << kd;
        // A hinge far below the bed: the flap's profile is 1 + O(d / l) over the depth, and
        // so is its transfer function relative to the piston's (here d/l = 1e-4).
        EXPECT_NEAR(flap_transfer(kd, 1.0, -1e4) / piston_transfer(kd), 1.0, 1e-4) << kd;
        EXPECT_DOUBLE_EQ(paddle_transfer(PaddleShape{true, 0.2}, kd, 1.0), flap_transfer(kd, 1.0, 0.2));
        EXPECT_DOUBLE_EQ(paddle_transfer(PaddleShape{}, kd, 1.0), piston_transfer(kd));
    }
    // Limits of the bed-hinged flap: kd/2 (1 - kd^2/12) in shallow water (the mean of f over
    // the depth is 1/2), 2 (1 - 1/kd) + O(e^-kd) in deep water (-> 2: only the top moves the
    // water, as for the piston).
    EXPECT_NEAR(flap_transfer(1e-3, 1.0, 0.0) / 1e-3, 0.5, 1e-6);
    EXPECT_NEAR(flap_transfer(20.0, 1.0, 0.0), 2 * (1 - 1 / 20.0), 1e-6);
}

TEST(FlapTransfer, PaddlesUseIt) {
    RegularWaveParams w;
    w.depth = 0.148;
    w.height = 0.04;
    w.period = 0.78;
    w.shape = PaddleShape{true, 0.02};
    const RegularPaddle p(w);
    EXPECT_DOUBLE_EQ(p.transfer(), flap_transfer(p.k(), 0.148, 0.02));
    EXPECT_DOUBLE_EQ(p.first_amplitude(), 0.02 / p.transfer());
    w.order = 2;
    EXPECT_THROW(RegularPaddle{w}, std::invalid_argument);   // second order is for pistons
    w.order = 1;
    w.shape.hinge_height = 0.148;
    EXPECT_THROW(RegularPaddle{w}, std::invalid_argument);   // hinge at the still water

    surge::PistonSpectrum s;
    s.mkbound = 3;
    s.depth = 0.148;
    s.waveheight = 0.04;
    s.waveperiod = 1;
    s.waves = 20;
    const IrregularPaddle flap = irregular_paddle(s, 9.81, PaddleShape{true, 0.0});
    const IrregularPaddle piston = irregular_paddle(s, 9.81);
    ASSERT_EQ(flap.components().size(), 20u);
    for (std::size_t i = 0; i < 20; ++i) {
        EXPECT_DOUBLE_EQ(flap.components()[i].amplitude, piston.components()[i].amplitude);   // the same sea
        EXPECT_NEAR(flap.stroke_amplitude(i), flap.components()[i].amplitude / flap_transfer(flap.wavenumber(i), 0.148, 0),
                    1e-15);
    }
}

// make_drivers turns a flap's mkbound (over its mvnull objreal) about the hinge: the hinge
// axis stays put, the paddle line through the still-water point meets the still water at
// x = X(t) from its rest place (the paddle theory's displacement), every point moves at
// omega x (r - p0) (against a central difference of the positions), and a second wavemaker
// on the same mkbound is an error.
TEST(FlapDriver, TurnsAboutTheHingeAndPutsTheStillWaterPointAtX) {
    surge::CaseModel m;
    m.dim = 2;
    surge::FlapRegular f;
    f.wave.mkbound = 10;
    f.wave.depth = 0.3;
    f.wave.waveheight = 0.04;
    f.wave.waveperiod = 0.9;
    f.wave.ramp = 1;
    f.hinge.axis0 = surge::Vec3(0.2, 0, 0.05);
    f.hinge.axis1 = surge::Vec3(0.2, 1, 0.05);
    f.hinge.variabledraft = 0.05;   // the bed at z = 0, still water at z = 0.3
    m.regular_flaps.push_back(f);
    surge::MotionGroup g;
    g.ref = 10;
    g.mkbounds = {10};
    surge::MotionSegment seg;
    seg.kind = "mvnull";
    g.segments = {seg};
    m.motions.push_back(g);
    const auto drivers = make_drivers(m);
    ASSERT_EQ(drivers.size(), 1u);
    EXPECT_EQ(drivers[0]->name(), "flap mkbound=10");
    const auto& flap = dynamic_cast<const FlapDriver&>(*drivers[0]);
    EXPECT_DOUBLE_EQ(flap.lever(), 0.25);
    const RegularPaddle paddle = regular_paddle(f.wave, 9.81, PaddleShape{true, 0.05});
    EXPECT_DOUBLE_EQ(paddle.transfer(), flap_transfer(paddle.k(), 0.3, 0.05));
    const surge::Vec3 top0(0.2, 0, 0.3), below(0.19, 0, 0.12);
    int positive = 0;
    for (double t : {0.0, 0.3, 0.95, 1.4, 2.2}) {
        const RigidPose pose = drivers[0]->pose(t);
        const double x = paddle.displacement(t);
        EXPECT_DOUBLE_EQ(flap.displacement(t), x);
        EXPECT_LE((pose.position(f.hinge.axis0) - f.hinge.axis0).norm(), 1e-15) << t;
        EXPECT_LE((pose.position(f.hinge.axis1) - f.hinge.axis1).norm(), 1e-15) << t;
        const surge::Vec3 r = pose.position(top0) - f.hinge.axis0;
        EXPECT_NEAR(r.x() / r.z() * 0.25, x, 1e-15) << t;
        EXPECT_NEAR(r.norm(), 0.25, 1e-15) << t;   // rigid
        if (x > 1e-3) {
            EXPECT_GT(r.x(), 0) << "a positive X leans the paddle towards +x";
            ++positive;
        }
        const double h = 1e-6;
        for (const surge::Vec3& r0 : {top0, below}) {
            const surge::Vec3 v_fd = (drivers[0]->pose(t + h).position(r0) - drivers[0]->pose(t - h).position(r0)) / (2 * h);
            EXPECT_LE((pose.velocity(pose.position(r0)) - v_fd).norm(), 1e-6) << t;
        }
    }
    EXPECT_GT(positive, 0);
    surge::PistonRegular p;
    p.mkbound = 10;
    p.depth = 0.3;
    p.waveheight = 0.04;
    p.waveperiod = 0.9;
    m.regular_pistons.push_back(p);
    EXPECT_THROW(make_drivers(m), surge::RunError);
    m.regular_pistons.clear();
    m.regular_flaps[0].hinge.axis1 = m.regular_flaps[0].hinge.axis0;
    EXPECT_THROW(make_drivers(m), surge::RunError);
}
