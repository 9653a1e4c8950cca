// Piston wavemaker for regular waves (execution/special/wavepaddles/piston) as a
// PoseDriver: a pure translation along pistondir, T(t) = X(t) dir, v = dX/dt dir, with X(t)
// the first- or second-order trajectory of regular_paddle.hpp.
#pragma once

#include "surge/solver/waves/motion.hpp"
#include "surge/solver/waves/regular_paddle.hpp"

#include <string>
#include <vector>

namespace surge::solver {

// The paddle theory of a piston element; throws RunError naming the mkbound for a
// non-physical wave.
RegularPaddle regular_paddle(const PistonRegular& p, double gravity);

class PistonRegularDriver : public PoseDriver {
public:
    // `mks`: absolute mk values of the piston's particles.
    PistonRegularDriver(const PistonRegular& p, double gravity, std::vector<int> mks);
    const std::vector<int>& mks() const override { return mks_; }
    RigidPose pose(double t) const override;
    std::string name() const override;
    const RegularPaddle& paddle() const { return paddle_; }

private:
    RegularPaddle paddle_;
    Vec3 dir_{1, 0, 0};
    int mkbound_ = 0;
    std::vector<int> mks_;
};

}  // namespace surge::solver
