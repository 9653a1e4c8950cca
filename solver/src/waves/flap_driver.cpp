#include "surge/solver/waves/flap_driver.hpp"

#include "surge/core/errors.hpp"
#include "surge/solver/waves/piston_regular.hpp"
#include "surge/solver/waves/piston_spectrum.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace surge::solver {

FlapDriver::FlapDriver(std::string element, int mkbound, const FlapHinge& hinge, double depth, Paddle paddle,
                       std::vector<int> mks)
    : element_(std::move(element)), mkbound_(mkbound), p0_(hinge.axis0), lever_(depth - hinge.variabledraft),
      paddle_(std::move(paddle)), mks_(std::move(mks)) {
    const Vec3 a = hinge.axis1 - hinge.axis0;
    if (!(a.norm() > 0))
        throw RunError(element_ + " mkbound " + std::to_string(mkbound_) + ": flapaxis0 and flapaxis1 coincide");
    axis_ = a.normalized();
    if (!(lever_ > 0))
        throw RunError(element_ + " mkbound " + std::to_string(mkbound_) +
                       ": the hinge (variabledraft) must lie below the still water (< depth)");
}

double FlapDriver::displacement(double t) const {
    return std::visit([t](const auto& p) { return p.displacement(t); }, paddle_);
}

double FlapDriver::velocity(double t) const {
    return std::visit([t](const auto& p) { return p.velocity(t); }, paddle_);
}

RigidPose FlapDriver::pose(double t) const {
    const double q = displacement(t) / lever_;
    const double theta = std::atan(q), rate = velocity(t) / lever_ / (1 + q * q);
    RigidPose p;
    p.rot = Eigen::AngleAxisd(theta, axis_).toRotationMatrix();
    p.trans = p0_ - p.rot * p0_;
    p.ang_vel = rate * axis_;
    p.lin_vel = -p.ang_vel.cross(p0_);
    return p;
}

std::string FlapDriver::name() const { return element_ + " mkbound=" + std::to_string(mkbound_); }

std::vector<std::unique_ptr<PoseDriver>> make_flap_drivers(const CaseModel& model, double gravity) {
    std::vector<std::unique_ptr<PoseDriver>> out;
    auto shape = [](const FlapHinge& h) { return PaddleShape{true, h.variabledraft}; };
    for (const FlapRegular& f : model.regular_flaps)
        out.push_back(std::make_unique<FlapDriver>(
            "flap", f.wave.mkbound, f.hinge, f.wave.depth, regular_paddle(f.wave, gravity, shape(f.hinge)),
            std::vector<int>{absolute_mkbound(model, f.wave.mkbound)}));
    for (const FlapSpectrum& f : model.spectrum_flaps)
        out.push_back(std::make_unique<FlapDriver>(
            "flap_spectrum", f.wave.mkbound, f.hinge, f.wave.depth, irregular_paddle(f.wave, gravity, shape(f.hinge)),
            std::vector<int>{absolute_mkbound(model, f.wave.mkbound)}));
    return out;
}

}  // namespace surge::solver
