#include "surge/solver/waves/motion.hpp"

#include "surge/core/errors.hpp"
#include "surge/solver/waves/euler_angles.hpp"
#include "surge/solver/waves/flap_driver.hpp"
#include "surge/solver/waves/piston_driver.hpp"
#include "surge/solver/waves/piston_regular.hpp"
#include "surge/solver/waves/piston_spectrum.hpp"

#include <algorithm>
#include <iterator>
#include <tuple>

#include <cmath>

namespace surge::solver {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

// What one segment hands to the next, as DualSPHysics' running motion data: the straight
// velocity (mvrect, mvrectace), the angular speed (mvrot*, mvcir*), the sinusoids' phases,
// and where each circular motion's reference point is now. A segment that names no velini
// or phase starts from these; everything else starts at zero.
struct Chain {
    RigidPose pose;
    Vec3 lin_rate{0, 0, 0};  // m/s
    double ang_rate = 0;     // deg/s
    Vec3 phase{0, 0, 0};     // rad, mvrectsinu
    double phase_uni = 0;    // rad, mvrotsinu and mvcirsinu
    // mvcir*: ref point as written -> where it is. DualSPHysics keeps one point per distinct
    // ref of an object, moved only by the circular motions that name it.
    std::vector<std::pair<Vec3, Vec3>> refs;

    Vec3& ref_point(const Vec3& written) {
        for (auto& [w, now] : refs)
            if (w == written) return now;
        refs.emplace_back(written, written);
        return refs.back().second;
    }
};

// An angle swept so far and its rate (rad, rad/s).
struct Sweep {
    double theta = 0;
    double omega = 0;
};

// Uniformly accelerated: theta = w0 tau + alpha tau^2 / 2, omega = w0 + alpha tau.
Sweep accelerated(double w0, double alpha, double tau) {
    return {w0 * tau + 0.5 * alpha * tau * tau, w0 + alpha * tau};
}

// Sinusoid with amplitude a, frequency f, phase phi: a (sin(2 pi f tau + phi) - sin phi),
// rate 2 pi f a cos(2 pi f tau + phi).
Sweep sinusoid(double a, double f, double phi, double tau) {
    const double om = 2 * kPi * f;
    return {a * (std::sin(om * tau + phi) - std::sin(phi)), a * om * std::cos(om * tau + phi)};
}

// A table's value at time t, linear between rows, and its slope there; after the last
// row the last value and no slope (DualSPHysics keeps the last position). Rows are the
// intervals (t_i-1, t_i], as DualSPHysics searches them.
template <class V>
std::pair<V, V> sampled(const std::vector<double>& times, const std::vector<V>& values, double t) {
    const auto hi = std::lower_bound(times.begin(), times.end(), t);
    const V zero = values.front() - values.front();
    if (hi == times.end()) return {values.back(), zero};
    if (hi == times.begin()) return {values.front(), zero};
    const std::size_t k = std::size_t(hi - times.begin());
    const double dt = times[k] - times[k - 1];
    const V slope = (values[k] - values[k - 1]) / dt;
    return {values[k - 1] + (t - times[k - 1]) * slope, slope};
}

// The axis of a DualSPHysics turn by a positive angle: it turns particles with
// JMatrix4::MatrixRot(ang, axisp1, axisp2) (JMotionObj, JSphCpu::MoveMatBound), which is
// clockwise seen looking from axisp1 towards axisp2, so by the right-hand rule the turn is
// about axisp1 - axisp2 (its own comment: MatrixRotY(a), a right-hand turn about +y, is
// MatrixRot(a, 0, -y)).
Vec3 turn_axis(const MotionSegment& seg) { return (seg.axis_p1 - seg.axis_p2).normalized(); }

// Turns the body by s.theta about the axis through p1 along u at rate s.omega:
// x' = Q (x - p1) + p1, so R' = Q R and T' = Q (T - p1) + p1; v = omega u x (x - p1).
void rotate(RigidPose& p, const MotionSegment& seg, const Sweep& s) {
    const Vec3 u = turn_axis(seg);
    const Eigen::Matrix3d q = Eigen::AngleAxisd(s.theta, u).toRotationMatrix();
    p.rot = q * p.rot;
    p.trans = q * (p.trans - seg.axis_p1) + seg.axis_p1;
    p.ang_vel = s.omega * u;
    p.lin_vel = -p.ang_vel.cross(seg.axis_p1);
}

// DualSPHysics' circular motion "without rotation": the reference point c turns by
// s.theta about the axis and the body translates with it, keeping its orientation:
// c' = Q (c - p1) + p1, T' = T + c' - c; every point moves at omega u x (c' - p1).
void carry_around(Chain& ch, const MotionSegment& seg, const Sweep& s) {
    const Vec3 u = turn_axis(seg);
    Vec3& c = ch.ref_point(seg.ref);
    const Vec3 moved = Eigen::AngleAxisd(s.theta, u) * (c - seg.axis_p1) + seg.axis_p1;
    ch.pose.trans += moved - c;
    ch.pose.lin_vel = s.omega * u.cross(moved - seg.axis_p1);
    ch.pose.ang_vel.setZero();
    c = moved;
}

// Translates the body by d at velocity v.
void translate(RigidPose& p, const Vec3& d, const Vec3& v) {
    p.trans += d;
    p.lin_vel = v;
    p.ang_vel.setZero();
}

// Per axis: x = A (sin(2 pi f tau + phi) - sin phi) (mvrectsinu).
void translate_sinusoid(RigidPose& p, const MotionSegment& s, const Vec3& phi, double tau) {
    Vec3 d, v;
    for (int k = 0; k < 3; ++k) {
        const Sweep w = sinusoid(s.ampl[k], s.freq[k], phi[k], tau);
        d[k] = w.theta;
        v[k] = w.omega;
    }
    translate(p, d, v);
}

// The table's change since its first row, tau seconds into it (mvrectfile, mvrotfile):
// the file's clock starts at its first time, as in DualSPHysics.
template <class V>
std::pair<V, V> since_first_row(const std::vector<double>& times, const std::vector<V>& values,
                                double tau) {
    auto [value, slope] = sampled(times, values, times.front() + tau);
    return {value - values.front(), slope};
}

Sweep file_sweep(const MotionSegment& s, double tau) {
    const auto [ang, rate] = since_first_row(s.sample_time, s.sample_ang, tau);
    return {ang * kDeg, rate * kDeg};
}

// mvrotadvfile, mvpathfile: the change since the file's first row, tau seconds into it (as
// for mvrectfile and mvrotfile): the turn R = E(a(t)) E(a0)^T (euler_angles.hpp) about the
// center C and, for mvpathfile, the travel D = P(t) - P0. Applied to the pose at the
// segment's start as x' = R x + c, with
//     movecenter:  c = C + D - R C     (the center travels with the path, the body turns about it)
//     otherwise:   c = C + R (D - C)   (the body travels by D, then turns about the fixed C),
// so R' = R R0, T' = R T0 + c; every point moves at w x (x' - c) + dc/dt.
void euler_file_turn(RigidPose& p, const MotionSegment& s, double tau) {
    const auto [da, rate] = since_first_row(s.sample_time, s.sample_euler, tau);
    const Vec3 a0 = s.sample_euler.front() * kDeg, a = a0 + da * kDeg;
    const Eigen::Matrix3d r = euler_rotation(s.euler_axes, s.euler_intrinsic, a) *
                              euler_rotation(s.euler_axes, s.euler_intrinsic, a0).transpose();
    const Vec3 w = euler_angular_velocity(s.euler_axes, s.euler_intrinsic, a, rate * kDeg);
    Vec3 d = Vec3::Zero(), v = Vec3::Zero();
    if (s.kind == "mvpathfile") std::tie(d, v) = since_first_row(s.sample_time, s.sample_pos, tau);
    const Vec3& c0 = s.center;
    Vec3 c, c_rate;
    if (s.kind == "mvpathfile" && s.movecenter) {
        c = c0 + d - r * c0;
        c_rate = v - w.cross(r * c0);
    } else {
        c = c0 + r * (d - c0);
        c_rate = w.cross(r * (d - c0)) + r * v;
    }
    p.rot = r * p.rot;
    p.trans = r * p.trans + c;
    p.ang_vel = w;
    p.lin_vel = c_rate - w.cross(c);
}

// Advances the chain by `tau` seconds of segment `s`: the pose, its velocity at the end,
// and the running values the next segment may start from (reset first, as DualSPHysics
// resets them at every segment).
void apply_segment(const MotionSegment& s, double tau, Chain& ch) {
    const Vec3 lin0 = s.vel_prev ? ch.lin_rate : s.velocity;
    const double ang0 = (s.vel_prev ? ch.ang_rate : s.ang_velocity) * kDeg;
    const Vec3 phase0 = s.phase_prev ? ch.phase : s.phase;  // rad (gencase converts degrees)
    const double phase_uni0 = s.phase_prev ? ch.phase_uni : s.sinu_phase;
    ch.lin_rate.setZero();
    ch.ang_rate = 0;
    ch.phase.setZero();
    ch.phase_uni = 0;
    RigidPose& p = ch.pose;
    const std::string& k = s.kind;
    if (k == "mvnull" || k == "wait") {
        translate(p, Vec3::Zero(), Vec3::Zero());
    } else if (k == "mvrect") {
        translate(p, s.velocity * tau, s.velocity);
        ch.lin_rate = s.velocity;
    } else if (k == "mvrectace") {
        // x = v0 tau + a tau^2 / 2, v = v0 + a tau.
        ch.lin_rate = lin0 + tau * s.acceleration;
        translate(p, lin0 * tau + 0.5 * tau * tau * s.acceleration, ch.lin_rate);
    } else if (k == "mvrot" || k == "mvcir") {
        const Sweep w{ang0 * tau, ang0};
        k == "mvrot" ? rotate(p, s, w) : carry_around(ch, s, w);
        ch.ang_rate = s.ang_velocity;
    } else if (k == "mvrotace" || k == "mvcirace") {
        const Sweep w = accelerated(ang0, s.ang_acceleration * kDeg, tau);
        k == "mvrotace" ? rotate(p, s, w) : carry_around(ch, s, w);
        ch.ang_rate = w.omega / kDeg;
    } else if (k == "mvrectsinu") {
        translate_sinusoid(p, s, phase0, tau);
        ch.phase = phase0 + 2 * kPi * tau * s.freq;
    } else if (k == "mvrotsinu" || k == "mvcirsinu") {
        const Sweep w = sinusoid(s.sinu_ampl * kDeg, s.sinu_freq, phase_uni0, tau);
        k == "mvrotsinu" ? rotate(p, s, w) : carry_around(ch, s, w);
        ch.phase_uni = phase_uni0 + 2 * kPi * s.sinu_freq * tau;
    } else if (k == "mvrectfile") {
        const auto [d, v] = since_first_row(s.sample_time, s.sample_pos, tau);
        translate(p, d, v);
    } else if (k == "mvrotfile") {
        rotate(p, s, file_sweep(s, tau));
    } else if (k == "mvrotadvfile" || k == "mvpathfile") {
        euler_file_turn(p, s, tau);
    }
}

// The kinds apply_segment runs, in the order the error message lists them.
constexpr const char* kKinds[] = {"mvnull", "wait", "mvrect", "mvrectace", "mvrot", "mvrotace",
                                  "mvcir", "mvcirace", "mvrectsinu", "mvrotsinu", "mvcirsinu",
                                  "mvrectfile", "mvrotfile", "mvrotadvfile", "mvpathfile"};

bool known_kind(const std::string& k) {
    return std::find(std::begin(kKinds), std::end(kKinds), k) != std::end(kKinds);
}

// "mvnull, wait, ..., mvrotadvfile or mvpathfile"
std::string kinds_listed() {
    std::string out;
    const std::size_t n = std::size(kKinds);
    for (std::size_t i = 0; i < n; ++i) out += (i == 0 ? "" : i + 1 == n ? " or " : ", ") + std::string(kKinds[i]);
    return out;
}

// A file motion needs at least two rows of increasing times (gencase checks the file).
bool table_ok(const MotionSegment& s) {
    const std::size_t n = s.sample_time.size();
    if (s.kind == "mvrectfile") return n >= 2 && s.sample_pos.size() == n;
    if (s.kind == "mvrotfile") return n >= 2 && s.sample_ang.size() == n;
    if (s.kind == "mvrotadvfile") return n >= 2 && s.sample_euler.size() == n;
    if (s.kind == "mvpathfile") return n >= 2 && s.sample_euler.size() == n && s.sample_pos.size() == n;
    return true;
}

}  // namespace

ImposedMotion::ImposedMotion(const MotionGroup& group, std::vector<int> mks)
    : group_(group), mks_(std::move(mks)) {
    const std::string where = "casedef/motion objreal ref=" + std::to_string(group_.ref) + ": motion '";
    for (const auto& s : group_.segments) {
        if (!known_kind(s.kind))
            throw RunError(where + s.kind + "' is not supported (expected " + kinds_listed() + ")");
        if (!table_ok(s))
            throw RunError(where + s.kind + "' has no table of at least two rows in the case");
    }
}

RigidPose ImposedMotion::pose(double t) const {
    Chain ch;
    RigidPose& p = ch.pose;
    if (group_.segments.empty() || t <= 0) return p;
    int s = group_.first;
    double tau = t;
    // A chain may loop (next points back); each pass consumes a positive duration.
    for (int guard = 0; guard < 10000000; ++guard) {
        if (s < 0 || s >= int(group_.segments.size())) {
            p.lin_vel.setZero();
            p.ang_vel.setZero();
            return p;
        }
        const MotionSegment& seg = group_.segments[std::size_t(s)];
        const bool forever = seg.duration <= 0;
        if (forever || tau <= seg.duration) {
            apply_segment(seg, tau, ch);
            return p;
        }
        apply_segment(seg, seg.duration, ch);
        tau -= seg.duration;
        s = seg.next;
    }
    return p;
}

std::string ImposedMotion::name() const { return "motion ref=" + std::to_string(group_.ref); }

int absolute_mkbound(const CaseModel& model, int mkbound) {
    for (const auto& m : model.mks)
        if (m.type != ParticleType::Fluid && m.mkvalue == mkbound) return m.mk;
    return model.mkboundfirst + mkbound;
}

std::vector<std::unique_ptr<PoseDriver>> make_drivers(const CaseModel& model) {
    // Floating bodies are not here: the solver drives them (FloatingSystem, wcsph_floating.cpp).
    std::vector<std::unique_ptr<PoseDriver>> out;
    // A wavemaker's (piston's or flap's) mkbound usually also has an objreal with only
    // mvnull: DualSPHysics needs it to make the particles moving, and the wavemaker then
    // drives them. So the wavemaker wins over an mvnull-only objreal; an objreal with a real
    // motion for the same mkbound is an error (two motions for one body, one would be
    // silently dropped).
    const std::vector<int> piston_mkbounds = model.wavemaker_mkbounds();
    for (std::size_t i = 0; i < piston_mkbounds.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (piston_mkbounds[i] == piston_mkbounds[j])
                throw RunError("execution/special/wavepaddles: two wavemakers for mkbound " +
                               std::to_string(piston_mkbounds[i]));
    const double gravity = model.constants.gravity.norm();
    for (const auto& p : model.pistons)
        out.push_back(std::make_unique<PistonSolitaryDriver>(
            p, gravity, std::vector<int>{absolute_mkbound(model, p.mkbound)}));
    for (const auto& p : model.regular_pistons)
        out.push_back(std::make_unique<PistonRegularDriver>(
            p, gravity, std::vector<int>{absolute_mkbound(model, p.mkbound)}));
    for (const auto& p : model.spectrum_pistons)
        out.push_back(std::make_unique<PistonSpectrumDriver>(
            p, gravity, std::vector<int>{absolute_mkbound(model, p.mkbound)}));
    for (auto& d : make_flap_drivers(model, gravity)) out.push_back(std::move(d));
    for (const auto& g : model.motions) {
        std::vector<int> mks;
        for (int mb : g.mkbounds) {
            if (std::find(piston_mkbounds.begin(), piston_mkbounds.end(), mb) ==
                piston_mkbounds.end()) {
                mks.push_back(absolute_mkbound(model, mb));
                continue;
            }
            for (const auto& s : g.segments)
                if (s.kind != "mvnull")
                    throw RunError("casedef/motion objreal ref=" + std::to_string(g.ref) +
                                   " moves mkbound " + std::to_string(mb) + " with '" + s.kind +
                                   "', which is also a wavemaker: give it only "
                                   "mvnull (the wavemaker drives it) or remove the wavemaker");
        }
        if (!mks.empty()) out.push_back(std::make_unique<ImposedMotion>(g, std::move(mks)));
    }
    return out;
}

}  // namespace surge::solver
