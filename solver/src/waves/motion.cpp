#include "surge/solver/waves/motion.hpp"

#include "surge/core/errors.hpp"
#include "surge/solver/waves/piston_driver.hpp"
#include "surge/solver/waves/piston_regular.hpp"

#include <algorithm>

#include <cmath>

namespace surge::solver {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Advances `p` by `tau` seconds of segment `s` and sets its velocity to the one at the end.
void apply_segment(const MotionSegment& s, double tau, RigidPose& p) {
    if (s.kind == "mvnull") {
        p.lin_vel.setZero();
        p.ang_vel.setZero();
    } else if (s.kind == "mvrect") {
        p.trans += s.velocity * tau;
        p.lin_vel = s.velocity;
        p.ang_vel.setZero();
    } else if (s.kind == "mvrectace") {
        // x = v0 tau + a tau^2 / 2, v = v0 + a tau (velocity = initial velocity).
        p.trans += s.velocity * tau + 0.5 * tau * tau * s.acceleration;
        p.lin_vel = s.velocity + tau * s.acceleration;
        p.ang_vel.setZero();
    } else if (s.kind == "mvrot") {
        // Rotation by angle w tau about the axis p1 -> p2 (right-hand rule), w in deg/s:
        // x' = Q (x - p1) + p1, so R' = Q R and T' = Q (T - p1) + p1.
        const Vec3 u = (s.axis_p2 - s.axis_p1).normalized();
        const double w = s.ang_velocity * kDeg;
        const Eigen::Matrix3d q = Eigen::AngleAxisd(w * tau, u).toRotationMatrix();
        p.rot = q * p.rot;
        p.trans = q * (p.trans - s.axis_p1) + s.axis_p1;
        p.ang_vel = w * u;
        p.lin_vel = -p.ang_vel.cross(s.axis_p1);
    } else if (s.kind == "mvrectsinu") {
        // x = A (sin(2 pi f tau + phi) - sin(phi)), per axis; v = 2 pi f A cos(...).
        Vec3 phi = s.phase_in_deg ? Vec3(s.phase * kDeg) : s.phase;
        for (int k = 0; k < 3; ++k) {
            const double om = 2 * 3.14159265358979323846 * s.freq[k];
            p.trans[k] += s.ampl[k] * (std::sin(om * tau + phi[k]) - std::sin(phi[k]));
            p.lin_vel[k] = s.ampl[k] * om * std::cos(om * tau + phi[k]);
        }
        p.ang_vel.setZero();
    }
}

bool known_kind(const std::string& k) {
    return k == "mvnull" || k == "mvrect" || k == "mvrectace" || k == "mvrot" ||
           k == "mvrectsinu";
}

}  // namespace

ImposedMotion::ImposedMotion(const MotionGroup& group, std::vector<int> mks)
    : group_(group), mks_(std::move(mks)) {
    for (const auto& s : group_.segments)
        if (!known_kind(s.kind))
            throw RunError("casedef/motion objreal ref=" + std::to_string(group_.ref) +
                           ": motion '" + s.kind +
                           "' is not supported (expected mvnull, mvrect, mvrectace, mvrot or "
                           "mvrectsinu)");
}

RigidPose ImposedMotion::pose(double t) const {
    RigidPose p;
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
            apply_segment(seg, tau, p);
            return p;
        }
        apply_segment(seg, seg.duration, p);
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
    // A piston's mkbound usually also has an objreal with only mvnull: DualSPHysics needs
    // it to make the particles moving, and the wavemaker then drives them. So the piston
    // wins over an mvnull-only objreal; an objreal with a real motion for the same
    // mkbound is an error (two motions for one body, one would be silently dropped).
    const std::vector<int> piston_mkbounds = model.wavemaker_mkbounds();
    for (std::size_t i = 0; i < piston_mkbounds.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (piston_mkbounds[i] == piston_mkbounds[j])
                throw RunError("execution/special/wavepaddles: two pistons for mkbound " +
                               std::to_string(piston_mkbounds[i]));
    const double gravity = model.constants.gravity.norm();
    for (const auto& p : model.pistons)
        out.push_back(std::make_unique<PistonSolitaryDriver>(
            p, gravity, std::vector<int>{absolute_mkbound(model, p.mkbound)}));
    for (const auto& p : model.regular_pistons)
        out.push_back(std::make_unique<PistonRegularDriver>(
            p, gravity, std::vector<int>{absolute_mkbound(model, p.mkbound)}));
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
                                   "', which is also a piston wavemaker: give it only "
                                   "mvnull (the piston drives it) or remove the piston");
        }
        if (!mks.empty()) out.push_back(std::make_unique<ImposedMotion>(g, std::move(mks)));
    }
    return out;
}

}  // namespace surge::solver
