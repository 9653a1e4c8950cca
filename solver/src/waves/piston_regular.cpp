#include "surge/solver/waves/piston_regular.hpp"

#include "surge/core/errors.hpp"

#include <stdexcept>

namespace surge::solver {

RegularPaddle regular_paddle(const PistonRegular& p, double gravity, const PaddleShape& shape) {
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
    w.shape = shape;
    try {
        return RegularPaddle(w);
    } catch (const std::invalid_argument& e) {
        throw RunError(std::string(shape.flap ? "flap" : "piston") + " mkbound " + std::to_string(p.mkbound) + ": " + e.what());
    }
}

PistonRegularDriver::PistonRegularDriver(const PistonRegular& p, double gravity,
                                         std::vector<int> mks)
    : PistonPoseDriver("piston", p.mkbound, p.pistondir, std::move(mks)),
      paddle_(regular_paddle(p, gravity)) {}

}  // namespace surge::solver
