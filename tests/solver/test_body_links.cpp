// Links between rigid bodies (execution/special/chrono link_*) on RigidWorld, against the
// mechanics they stand for, with no fluid and no contacts:
//  - a body hung from a hinge (or a ball joint) on the world is a compound pendulum:
//    small oscillations of period T = 2 pi sqrt(I_p / (m g d + k)), I_p = I_c + m d^2 the
//    inertia about the pivot, d the pivot's height above the centre, k the torsional
//    stiffness; with torsional damping c the swing decays as exp(-c t / (2 I_p));
//  - a linear spring of stiffness k to the world: T = 2 pi sqrt(m / k), decay
//    exp(-c t / (2 m)); between two bodies, equal and opposite forces (momentum kept);
//  - a Coulomb damper: constant deceleration F_c / m until the body stops.
// Tolerances: the bodies advance by ODE's semi-implicit Euler at dt = 1e-4 s, whose period
// error is O((w dt)^2) ~ 1e-7 here, and the periods are read from zero crossings
// interpolated linearly (error O(dt^2 / T^2)); 1e-3 relative leaves room for ODE's joint
// compliance (CFM 1e-9) and the amplitude correction theta^2/16 ~ 2e-5 of a 1 deg swing.
#include "surge/core/errors.hpp"
#include "surge/solver/bodies/rigid_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace surge;
using namespace surge::solver;

namespace {
constexpr double kG = 9.81, kDt = 1e-4;

// A cube of side a, density 1000 (m = 8 kg at a = 0.2), centred at c.
RigidBodySpec cube(const Vec3& c, double a = 0.2) {
    RigidBodySpec s;
    s.mass = 1000 * a * a * a;
    s.inertia = Eigen::Matrix3d::Identity() * s.mass * a * a / 6;
    s.center = c;
    s.shape.size = Vec3(a, a, a);
    s.shape.center = c;
    return s;
}

BodyLink link(const std::string& kind) {
    BodyLink l;
    l.kind = kind;
    l.name = "link_" + kind + " test";
    return l;
}

// The times at which f changes sign from negative to positive, over n steps.
std::vector<double> upward_crossings(RigidWorld& w, int steps, const std::function<double()>& f) {
    std::vector<double> out;
    double prev = f();
    for (int i = 1; i <= steps; ++i) {
        w.step(kDt, {}, {});
        const double now = f();
        if (prev < 0 && now >= 0) out.push_back(kDt * (i - 1 + prev / (prev - now)));
        prev = now;
    }
    return out;
}

double mean_period(const std::vector<double>& t) {
    EXPECT_GE(t.size(), 3u);
    return t.size() < 2 ? 0 : (t.back() - t.front()) / double(t.size() - 1);
}

// A cube hung from a pivot 0.3 m above its centre on a hinge about y (or a ball joint),
// started at the bottom with angular speed w0 about `axis`.
struct Pendulum {
    RigidWorld world{Vec3(0, 0, -kG), ContactSettingsOde{}};
    RigidBodySpec spec = cube(Vec3(0, 0, 0));
    double d = 0.3;
    int body = -1;
    Pendulum(const std::string& kind, double k, double c, const Vec3& axis, double w0) {
        spec.angular_velocity = w0 * axis;
        body = world.add_body(spec);
        BodyLink l = link(kind);
        l.point1 = Vec3(0, 0, d);
        l.axis = Vec3(0, 1, 0);
        l.stiffness = k;
        l.damping = c;
        l.mkbound1 = 0;
        world.add_link(l, body, -1);
    }
    double pivot_inertia() const { return spec.inertia(1, 1) + spec.mass * d * d; }
    double period(double k) const { return 2 * M_PI * std::sqrt(pivot_inertia() / (spec.mass * kG * d + k)); }
};
}  // namespace

TEST(BodyLinks, HingedBodyIsACompoundPendulum) {
    for (double k : {0.0, 40.0}) {
        Pendulum p("hinge", k, 0, Vec3(0, 1, 0), 0.05);
        const double want = p.period(k);
        const auto t = upward_crossings(p.world, int(6 * want / kDt), [&] { return p.world.state(p.body).center.x(); });
        EXPECT_NEAR(mean_period(t) / want, 1.0, 1e-3) << "k = " << k;
        // The pivot stays put: the centre keeps its distance d from it.
        const BodyState s = p.world.state(p.body);
        EXPECT_NEAR((s.center - Vec3(0, 0, p.d)).norm(), p.d, 1e-6);
        EXPECT_NEAR(s.center.y(), 0, 1e-12);   // a hinge about y: no motion across
    }
}

TEST(BodyLinks, TorsionalDampingOfAHingeDecaysTheSwing) {
    const double c = 0.5;
    Pendulum p("hinge", 0, c, Vec3(0, 1, 0), 0.05);
    // The peaks of the angular speed one damped period apart.
    std::vector<double> peaks, times;
    double prev = p.world.state(p.body).angular_velocity.y(), prev2 = prev;
    for (int i = 1; i < int(4 * p.period(0) / kDt); ++i) {
        p.world.step(kDt, {}, {});
        const double now = p.world.state(p.body).angular_velocity.y();
        if (prev > prev2 && prev >= now && prev > 0) peaks.push_back(prev), times.push_back(kDt * (i - 1));
        prev2 = prev;
        prev = now;
    }
    ASSERT_GE(peaks.size(), 3u);
    const double rate = c / (2 * p.pivot_inertia());
    for (std::size_t i = 1; i < peaks.size(); ++i)
        EXPECT_NEAR(std::log(peaks[i - 1] / peaks[i]) / (times[i] - times[i - 1]), rate, 0.01 * rate);
}

TEST(BodyLinks, BallJointSwingsInAnyVerticalPlane) {
    // A cube's inertia is isotropic: the period about a pivot does not depend on the plane,
    // and the torsional spring on the rotation vector acts as the hinge's on its angle.
    for (double k : {0.0, 40.0}) {
        Pendulum p("spheric", k, 0, Vec3(1, 1, 0).normalized(), 0.05);
        const double want = p.period(k);
        const auto t = upward_crossings(p.world, int(6 * want / kDt), [&] { return -p.world.state(p.body).center.x(); });
        EXPECT_NEAR(mean_period(t) / want, 1.0, 1e-3) << "k = " << k;
        const BodyState s = p.world.state(p.body);
        EXPECT_NEAR(s.center.x(), -s.center.y(), 1e-9);   // stays in the plane x = -y of its start
        EXPECT_NEAR((s.center - Vec3(0, 0, p.d)).norm(), p.d, 1e-6);
    }
}

TEST(BodyLinks, LinearSpringOscillatesAndDamps) {
    const double k = 800, m = 8;
    for (double c : {0.0, 4.0}) {
        RigidWorld w(Vec3(0, 0, 0), ContactSettingsOde{});
        RigidBodySpec s = cube(Vec3(0, 0, 0));
        s.linear_velocity = Vec3(0.1, 0, 0);
        const int b = w.add_body(s);
        BodyLink l = link("linearspring");
        l.point1 = Vec3(-1, 0, 0);   // on the world
        l.point2 = Vec3(0, 0, 0);    // the body's centre
        l.mkbound2 = 0;
        l.stiffness = k;
        l.damping = c;
        l.rest_length = 1;
        w.add_link(l, -1, b);
        const double w0 = std::sqrt(k / m), rate = c / (2 * m), wd = std::sqrt(w0 * w0 - rate * rate);
        const int steps = int(5.25 * 2 * M_PI / wd / kDt);   // to a crest of x
        const auto t = upward_crossings(w, steps, [&] { return w.state(b).center.x(); });
        EXPECT_NEAR(mean_period(t) / (2 * M_PI / wd), 1.0, 1e-3) << "c = " << c;
        // There x(t) = v0/wd e^(-rate t) sin(wd t) is near its crest, 0.9 v0/wd with damping.
        const double tt = kDt * steps;
        const double x = 0.1 / wd * std::exp(-rate * tt) * std::sin(wd * tt);
        EXPECT_NEAR(w.state(b).center.x(), x, 2e-3 * 0.1 / wd) << "c = " << c;
    }
}

TEST(BodyLinks, SpringBetweenTwoBodiesKeepsTheirMomentum) {
    RigidWorld w(Vec3(0, 0, 0), ContactSettingsOde{});
    RigidBodySpec a = cube(Vec3(0, 0, 0)), b = cube(Vec3(1.2, 0.3, 0), 0.1);
    a.linear_velocity = Vec3(0.2, -0.1, 0.05);
    const int ia = w.add_body(a), ib = w.add_body(b);
    BodyLink l = link("linearspring");
    l.point1 = Vec3(0.1, 0.1, 0);    // off-centre: the spring also turns the bodies
    l.point2 = Vec3(1.15, 0.3, 0.05);
    l.mkbound1 = 0;
    l.mkbound2 = 1;
    l.stiffness = 300;
    l.damping = 2;
    l.rest_length = 0.9;
    w.add_link(l, ia, ib);
    const Vec3 p0 = a.mass * a.linear_velocity;
    for (int i = 0; i < 20000; ++i) w.step(kDt, {}, {});
    const Vec3 p = a.mass * w.state(ia).linear_velocity + b.mass * w.state(ib).linear_velocity;
    EXPECT_LE((p - p0).norm(), 1e-12 * a.mass);
    EXPECT_GT(w.state(ib).linear_velocity.norm(), 0.01);   // the spring did act
    EXPECT_GT(w.state(ia).angular_velocity.norm(), 1e-3);
}

TEST(BodyLinks, CoulombDamperDeceleratesUniformlyUntilTheBodyStops) {
    RigidWorld w(Vec3(0, 0, 0), ContactSettingsOde{});
    RigidBodySpec s = cube(Vec3(0, 0, 0));
    s.linear_velocity = Vec3(0.3, 0, 0);
    const int b = w.add_body(s);
    BodyLink l = link("coulombdamping");
    l.point1 = Vec3(0, 0, 0);
    l.point2 = Vec3(2, 0, 0);    // on the world, ahead of the body
    l.mkbound1 = 0;
    l.damping = 4;               // N: 0.5 m/s^2 on 8 kg
    w.add_link(l, b, -1);
    for (int i = 0; i < 3000; ++i) w.step(kDt, {}, {});   // 0.3 s
    EXPECT_NEAR(w.state(b).linear_velocity.x(), 0.3 - 0.5 * 0.3, 1e-9);
    for (int i = 0; i < 12000; ++i) w.step(kDt, {}, {});  // past the stop at 0.6 s
    EXPECT_LE(std::abs(w.state(b).linear_velocity.x()), 0.5 * kDt + 1e-12);   // it dithers within one step's change
}

TEST(BodyLinks, BadLinksAreErrorsNamingTheLink) {
    RigidWorld w(Vec3(0, 0, -kG), ContactSettingsOde{});
    const int b = w.add_body(cube(Vec3(0, 0, 0)));
    BodyLink l = link("hinge");
    EXPECT_THROW(w.add_link(l, b, -1), RunError);   // zero rotvector
    l.axis = Vec3(0, 1, 0);
    try {
        w.add_link(l, -1, -1);
        FAIL() << "two fixed ends accepted";
    } catch (const RunError& e) {
        EXPECT_NE(std::string(e.what()).find("link_hinge test: both ends are fixed"), std::string::npos) << e.what();
    }
    l.kind = "pulley";
    EXPECT_THROW(w.add_link(l, b, -1), RunError);
}
