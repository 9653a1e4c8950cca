// Piston wavemaker for regular waves (execution/special/wavepaddles/piston) as a
// PistonPoseDriver (a translation along pistondir, piston_pose.hpp) with X(t) the first- or
// second-order trajectory of regular_paddle.hpp.
#pragma once

#include "surge/solver/waves/piston_pose.hpp"
#include "surge/solver/waves/regular_paddle.hpp"

#include <string>
#include <vector>

namespace surge::solver {

// The paddle theory of a piston element, or of a flap's (shape.flap, whose element is then
// named "flap" in messages); throws RunError naming the mkbound for a non-physical wave.
RegularPaddle regular_paddle(const PistonRegular& p, double gravity, const PaddleShape& shape = {});

class PistonRegularDriver : public PistonPoseDriver {
public:
    // `mks`: absolute mk values of the piston's particles.
    PistonRegularDriver(const PistonRegular& p, double gravity, std::vector<int> mks);
    double displacement(double t) const override { return paddle_.displacement(t); }
    double velocity(double t) const override { return paddle_.velocity(t); }
    const RegularPaddle& paddle() const { return paddle_; }

private:
    RegularPaddle paddle_;
};

}  // namespace surge::solver
