#include "surge/solver/waves/piston_regular.hpp"

#include "surge/core/errors.hpp"

#include <stdexcept>

namespace surge::solver {

RegularPaddle regular_paddle(const PistonRegular& p, double gravity) {
    RegularWaveParams w;
    w.depth = p.depth;
    w.height = p.waveheight;
    w.period = p.waveperiod;
    w.gravity = gravity;
    w.order = p.waveorder;
    w.gain = p.gainstroke;
    w.phase = p.phase * 3.14159265358979323846;
    w.ramp_periods = p.ramp;
    w.start = p.start;
    w.duration = p.duration;
    try {
        return RegularPaddle(w);
    } catch (const std::invalid_argument& e) {
        throw RunError("piston mkbound " + std::to_string(p.mkbound) + ": " + e.what());
    }
}

PistonRegularDriver::PistonRegularDriver(const PistonRegular& p, double gravity,
                                         std::vector<int> mks)
    : paddle_(regular_paddle(p, gravity)), mkbound_(p.mkbound), mks_(std::move(mks)) {
    if (!(p.pistondir.norm() > 0))
        throw RunError("piston mkbound " + std::to_string(p.mkbound) + ": pistondir is zero");
    dir_ = p.pistondir.normalized();
}

RigidPose PistonRegularDriver::pose(double t) const {
    RigidPose p;
    p.trans = paddle_.displacement(t) * dir_;
    p.lin_vel = paddle_.velocity(t) * dir_;
    return p;
}

std::string PistonRegularDriver::name() const {
    return "piston mkbound=" + std::to_string(mkbound_);
}

}  // namespace surge::solver
