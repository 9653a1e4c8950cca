// Boundary motion: how a group of boundary particles (one or more mkbound) moves.
//
// Every driver describes a rigid motion as a pose relative to the group's initial
// configuration:   r(t) = R(t) r0 + T(t),   v(x, t) = v_lin(t) + omega(t) x (x),
// so particles never drift (positions come from r0, not from summed increments) and the
// mDBC normals follow as n(t) = R(t) n0. The equations never see the driver: the solver
// asks each driver for its pose at the time of the (half) step and places its particles.
//
//  - ImposedMotion: casedef/motion (mvnull, wait, mvrect*, mvrot*, mvcir*, the sinusoids and
//    the file motions mvrectfile, mvrotfile whose tables the case holds), a pure
//    function of time.
//  - A piston wavemaker is a PoseDriver with T(t) = X(t) dir (see solitary_paddle.hpp).
//  - A floating body (FloatingDriver, floating_system.hpp) reports wants_force(); the solver
//    advances all bodies (FloatingSystem, fluid force and torque) before asking for the pose.
#pragma once

#include "surge/core/case_model.hpp"

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace surge::solver {

struct RigidPose {
    Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
    Vec3 trans{0, 0, 0};
    Vec3 lin_vel{0, 0, 0};   // velocity of the point at the origin
    Vec3 ang_vel{0, 0, 0};   // rad/s
    Vec3 position(const Vec3& r0) const { return rot * r0 + trans; }
    Vec3 velocity(const Vec3& r) const { return lin_vel + ang_vel.cross(r); }
};

class PoseDriver {
public:
    virtual ~PoseDriver() = default;
    // Absolute mk values of the particles this driver moves.
    virtual const std::vector<int>& mks() const = 0;
    virtual RigidPose pose(double t) const = 0;
    // Bodies driven by the fluid (floating, later): force and torque about `center` on the
    // group over [t, t+dt], called once per step before pose(t + dt).
    virtual bool wants_force() const { return false; }
    virtual void integrate(double /*t*/, double /*dt*/, const Vec3& /*force*/,
                           const Vec3& /*torque*/) {}
    virtual std::string name() const = 0;
};

// casedef/motion/objreal: the chain of segments, each starting where the previous one
// ended (pose; and velocity or phase where a segment gives no velini or phase, as in
// DualSPHysics).
class ImposedMotion : public PoseDriver {
public:
    // `mks`: absolute mk values of the group's mkbounds. Throws RunError for a segment kind
    // it does not know.
    ImposedMotion(const MotionGroup& group, std::vector<int> mks);
    const std::vector<int>& mks() const override { return mks_; }
    RigidPose pose(double t) const override;
    std::string name() const override;

private:
    MotionGroup group_;
    std::vector<int> mks_;
};

// Absolute mk of a boundary mkbound value: from model.mks when listed, else
// mkboundfirst + mkbound as GenCase numbers them.
int absolute_mkbound(const CaseModel& model, int mkbound);

// All drivers of a case: piston_solitary and piston wavemakers (piston_driver.hpp,
// piston_regular.hpp), then imposed
// motions. A piston's mkbound may also appear in an objreal with only mvnull segments (the
// DualSPHysics idiom that makes it a moving boundary): the piston drives it. Any other
// motion of a piston's mkbound is a RunError. Floating bodies are not made here: the solver
// drives them through FloatingSystem / FloatingDriver (floating_system.hpp).
std::vector<std::unique_ptr<PoseDriver>> make_drivers(const CaseModel& model);

}  // namespace surge::solver
