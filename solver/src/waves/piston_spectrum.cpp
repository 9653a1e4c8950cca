#include "surge/solver/waves/piston_spectrum.hpp"

#include "surge/core/errors.hpp"

#include <stdexcept>

namespace surge::solver {

IrregularPaddle irregular_paddle(const PistonSpectrum& p, double gravity, const PaddleShape& shape) {
    const std::string where =
        std::string(shape.flap ? "flap_spectrum" : "piston_spectrum") + " mkbound " + std::to_string(p.mkbound) + ": ";
    SeaState sea;
    if (p.spectrum == "jonswap") sea.shape = SpectrumShape::Jonswap;
    else if (p.spectrum == "pierson-moskowitz") sea.shape = SpectrumShape::PiersonMoskowitz;
    else throw RunError(where + "unknown spectrum '" + p.spectrum + "' (expected jonswap or pierson-moskowitz)");
    SpectrumGrid grid = SpectrumGrid::Random;
    if (p.discretization == "regular") grid = SpectrumGrid::Regular;
    else if (p.discretization != "random" && p.discretization != "stretched" && p.discretization != "cosstretched")
        throw RunError(where + "unknown discretization '" + p.discretization +
                       "' (expected regular, random, stretched or cosstretched)");
    sea.hs = p.waveheight;
    sea.tp = p.waveperiod;
    sea.gamma = p.peakcoef;
    IrregularWaveParams w;
    w.depth = p.depth;
    w.gravity = gravity;
    w.gain = p.gainstroke;
    w.serieini = p.serieini;
    w.autofit = p.serieini_autofit;
    w.ramp_time = p.ramptime;
    w.start = p.start;
    w.duration = p.duration;
    w.shape = shape;
    try {
        if (p.randomseed < 0) throw std::invalid_argument("randomseed must not be negative");
        return IrregularPaddle(discretise(sea, p.waves, grid, static_cast<unsigned>(p.randomseed)), w);
    } catch (const std::invalid_argument& e) {
        throw RunError(where + e.what());
    }
}

PistonSpectrumDriver::PistonSpectrumDriver(const PistonSpectrum& p, double gravity, std::vector<int> mks)
    : PistonPoseDriver("piston_spectrum", p.mkbound, p.pistondir, std::move(mks)),
      paddle_(irregular_paddle(p, gravity)) {}

}  // namespace surge::solver
