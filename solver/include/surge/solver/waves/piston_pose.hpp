// What every piston wavemaker shares (piston_solitary, piston): a pure translation along
// pistondir,
//     T(t) = X(t) dir,   v = dX/dt dir,   R = I,
// with X(t) and its rate from the subclass's paddle theory.
#pragma once

#include "surge/solver/waves/motion.hpp"

#include <string>
#include <vector>

namespace surge::solver {

class PistonPoseDriver : public PoseDriver {
public:
    const std::vector<int>& mks() const override { return mks_; }
    RigidPose pose(double t) const override;
    std::string name() const override;   // "ELEMENT mkbound=N"
    // Displacement along pistondir from the rest position, and its rate, at time t.
    virtual double displacement(double t) const = 0;
    virtual double velocity(double t) const = 0;
    const Vec3& direction() const { return dir_; }

protected:
    // `element`: the XML element, for names and messages; `mks`: absolute mk values of the
    // piston's particles. Throws RunError "ELEMENT mkbound N: pistondir is zero".
    PistonPoseDriver(std::string element, int mkbound, const Vec3& pistondir, std::vector<int> mks);
    // "ELEMENT mkbound N", the start of the subclass's error messages.
    std::string where() const;

private:
    std::string element_;
    int mkbound_ = 0;
    Vec3 dir_{1, 0, 0};
    std::vector<int> mks_;
};

}  // namespace surge::solver
