// Piston wavemaker for irregular waves (execution/special/wavepaddles/piston_spectrum) as a
// PistonPoseDriver (a translation along pistondir, piston_pose.hpp) with X(t) the
// first-order trajectory of irregular_paddle.hpp for the spectrum of wave_spectrum.hpp.
#pragma once

#include "surge/solver/waves/irregular_paddle.hpp"
#include "surge/solver/waves/piston_pose.hpp"

#include <vector>

namespace surge::solver {

// The paddle theory of a piston_spectrum element: spectrum "jonswap" or
// "pierson-moskowitz"; discretization regular, or random (stretched and cosstretched are
// drawn as random, docs/waves.md). shape: a piston, or a flap (whose element is then named
// "flap_spectrum" in messages). Throws RunError naming the mkbound otherwise.
IrregularPaddle irregular_paddle(const PistonSpectrum& p, double gravity, const PaddleShape& shape = {});

class PistonSpectrumDriver : public PistonPoseDriver {
public:
    // `mks`: absolute mk values of the piston's particles.
    PistonSpectrumDriver(const PistonSpectrum& p, double gravity, std::vector<int> mks);
    double displacement(double t) const override { return paddle_.displacement(t); }
    double velocity(double t) const override { return paddle_.velocity(t); }
    const IrregularPaddle& paddle() const { return paddle_; }

private:
    IrregularPaddle paddle_;
};

}  // namespace surge::solver
