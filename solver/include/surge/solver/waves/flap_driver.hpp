// Flap wavemakers (execution/special/wavepaddles/flap and flap_spectrum): the paddle's
// particles rotate rigidly about the hinge axis through axis0 and axis1 (unit vector a), by
// the angle that puts the paddle's still-water point at the displacement X(t) of the paddle
// theory (regular_paddle.hpp or irregular_paddle.hpp, with the flap's transfer function):
//     theta(t) = atan(X(t) / l),   l = depth - variabledraft (hinge to still water),
//     R = rotation by theta about a,   T = p0 - R p0,   omega = dtheta/dt a,
//     dtheta/dt = (dX/dt / l) / (1 + (X / l)^2),
// p0 = axis0, so every point r moves at omega x (r - p0). A positive X moves the paddle's
// top towards a x (0, 0, 1) (+x for an axis along +y, DualSPHysics' flapaxis0 -> flapaxis1).
#pragma once

#include "surge/solver/waves/irregular_paddle.hpp"
#include "surge/solver/waves/motion.hpp"
#include "surge/solver/waves/regular_paddle.hpp"

#include <string>
#include <variant>
#include <vector>

namespace surge::solver {

class FlapDriver : public PoseDriver {
public:
    using Paddle = std::variant<RegularPaddle, IrregularPaddle>;
    // `element`: "flap" or "flap_spectrum", for names and messages; `mks`: absolute mk values
    // of the flap's particles. Throws RunError for a zero axis or a hinge at or above the
    // still water.
    FlapDriver(std::string element, int mkbound, const FlapHinge& hinge, double depth, Paddle paddle,
               std::vector<int> mks);
    const std::vector<int>& mks() const override { return mks_; }
    RigidPose pose(double t) const override;
    std::string name() const override;   // "ELEMENT mkbound=N"
    // The still-water point's displacement X(t) and its rate.
    double displacement(double t) const;
    double velocity(double t) const;
    double lever() const { return lever_; }
    const Paddle& paddle() const { return paddle_; }

private:
    std::string element_;
    int mkbound_ = 0;
    Vec3 p0_{0, 0, 0}, axis_{0, 1, 0};
    double lever_ = 0;
    Paddle paddle_;
    std::vector<int> mks_;
};

// The drivers of model.regular_flaps and model.spectrum_flaps.
std::vector<std::unique_ptr<PoseDriver>> make_flap_drivers(const CaseModel& model, double gravity);

}  // namespace surge::solver
