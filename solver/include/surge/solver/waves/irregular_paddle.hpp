// Wavemaker trajectory for irregular waves, first order, of a piston
// (execution/special/wavepaddles/piston_spectrum) or a flap (flap_spectrum), X(t) being the
// displacement of the paddle's still-water point.
//
// Each component of the sea (wave_spectrum.hpp), of amplitude a_i, frequency f_i and phase
// phi_i, is made by its own sinusoid of the paddle, through the paddle's linear transfer
// function (paddle_transfer.hpp; Biesel 1951):
//     X(t) = sum_i a_i / m1(k_i d) sin(w_i tau + phi_i),   w_i^2 = g k_i tanh(k_i d),
//     eta(x, t) = sum_i a_i cos(w_i tau + phi_i - k_i x),   tau = t - start + t0,
// the superposition linear theory allows. t0 is `serieini`, the time into the series at
// which the paddle starts; with autofit, t0 moves forward to the first zero of X at or after
// serieini, so the piston starts from its rest position. Ramp: over the first `ramptime`
// seconds the displacement is multiplied by (t - start) / ramptime. gainstroke multiplies it;
// before start the piston is at rest, after start + duration (duration 0: never) it stays.
#pragma once

#include "surge/solver/waves/paddle_transfer.hpp"
#include "surge/solver/waves/wave_spectrum.hpp"

#include <vector>

namespace surge::solver {

struct IrregularWaveParams {
    double depth = 0;        // still-water depth d at the paddle, m
    double gravity = 9.81;   // |g|, m/s^2
    double gain = 1;         // gainstroke
    double serieini = 0;     // s
    bool autofit = false;
    double ramp_time = 0;    // s (0: none)
    double start = 0;        // s
    double duration = 0;     // s (0: to the end of the run)
    PaddleShape shape;       // piston (default) or flap
};

class IrregularPaddle {
public:
    // Throws std::invalid_argument for non-positive depth or gravity, no component, or a
    // negative ramp, serieini or duration, or a flap hinge at or above the still water.
    IrregularPaddle(std::vector<WaveComponent> sea, const IrregularWaveParams& p);

    const std::vector<WaveComponent>& components() const { return sea_; }
    double wavenumber(std::size_t i) const { return k_[i]; }
    // a_i / m1(k_i d): the i-th sinusoid's amplitude in the piston's displacement.
    double stroke_amplitude(std::size_t i) const { return s_[i]; }
    double series_start() const { return t0_; }   // serieini after autofit

    // Displacement from the rest position and its rate, at absolute time t.
    double displacement(double t) const;
    double velocity(double t) const;
    // The target linear sea at distance x in front of the paddle's rest face (no ramp, no
    // evanescent modes).
    double elevation(double t, double x) const;

private:
    double series(double tau) const;        // sum of the sinusoids at series time tau
    double series_rate(double tau) const;
    std::vector<WaveComponent> sea_;
    std::vector<double> omega_, k_, s_;
    IrregularWaveParams p_;
    double t0_ = 0;
};

}  // namespace surge::solver
