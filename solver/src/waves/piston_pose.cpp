#include "surge/solver/waves/piston_pose.hpp"

#include "surge/core/errors.hpp"

namespace surge::solver {

PistonPoseDriver::PistonPoseDriver(std::string element, int mkbound, const Vec3& pistondir,
                                   std::vector<int> mks)
    : element_(std::move(element)), mkbound_(mkbound), mks_(std::move(mks)) {
    if (!(pistondir.norm() > 0)) throw RunError(where() + ": pistondir is zero");
    dir_ = pistondir.normalized();
}

std::string PistonPoseDriver::where() const {
    return element_ + " mkbound " + std::to_string(mkbound_);
}

RigidPose PistonPoseDriver::pose(double t) const {
    RigidPose p;
    p.trans = displacement(t) * dir_;
    p.lin_vel = velocity(t) * dir_;
    return p;
}

std::string PistonPoseDriver::name() const {
    return element_ + " mkbound=" + std::to_string(mkbound_);
}

}  // namespace surge::solver
