// Wavemaker trajectory for regular waves: a piston of first or second order
// (execution/special/wavepaddles/piston, DualSPHysics' waveorder 1 or 2) or a flap of first
// order (wavepaddles/flap), X(t) being the displacement of the paddle's still-water point.
//
// Linear wavemaker theory (Biesel 1951; Dean & Dalrymple 1991, sec. 6.2): a paddle moving
// X(t) = S/2 sin(w t + phi) in water of depth d makes far from the paddle the progressive wave
//     eta(x, t) = H/2 cos(w t + phi - k x),   w^2 = g k tanh(k d),
// of height H = m1 S, m1 the paddle's transfer function (paddle_transfer.hpp; for a piston
// m1 = 2 sinh^2(kd) / (sinh(kd) cosh(kd) + kd), -> kd in shallow water, -> 2 in deep water).
//
// Second order (pistons only) (Madsen 1971, the form DualSPHysics documents, Altomare et al. 2017, Coastal
// Eng. 127): a first-order paddle also radiates a free second harmonic that travels at its own
// celerity and makes the height vary along the flume. Adding
//     X2(t) = H^2 / (32 d) (3 cosh(kd) / sinh^3(kd) - 2 / m1) sin(2 w t + 2 phi)
// suppresses it, leaving the Stokes second-order wave
//     eta = H/2 cos(th) + (k H^2 / 16) cosh(kd) (2 + cosh(2kd)) / sinh^3(kd) cos(2 th),
//     th = w t + phi - k x,
// whose crest-to-trough height is still H.
//
// Ramp (DualSPHysics' "periods of ramp", our reading: a linear gain): over the first
// `ramp` periods the whole displacement is multiplied by tau / (ramp T), so the paddle starts
// at rest instead of with its peak velocity. gainstroke multiplies the whole displacement.
// Before `start` the paddle is at rest; after start + duration (duration 0: never) it stays
// where it is.
#pragma once

#include "surge/solver/waves/paddle_transfer.hpp"

namespace surge::solver {

struct RegularWaveParams {
    double depth = 0;        // still-water depth d at the paddle, m
    double height = 0;       // target wave height H, m
    double period = 0;       // wave period T, s
    double gravity = 9.81;   // |g|, m/s^2
    int order = 1;           // 1 or 2
    double gain = 1;         // gainstroke
    double phase = 0;        // phi, rad (DualSPHysics gives it in units of pi)
    double ramp_periods = 0; // ramp length in periods (0: none)
    double start = 0;        // s
    double duration = 0;     // s (0: to the end of the run)
    PaddleShape shape;       // piston (default) or flap
};

// Wave number of w^2 = g k tanh(k d) (Newton from the Eckart 1952 approximation).
double dispersion_wavenumber(double omega, double depth, double gravity);

class RegularPaddle {
public:
    // Throws std::invalid_argument for non-positive depth, height, period or gravity, an
    // order other than 1 or 2, second order for a flap, a flap hinge at or above the still
    // water, or a negative ramp or duration.
    explicit RegularPaddle(const RegularWaveParams& p);

    double k() const { return k_; }
    double omega() const { return omega_; }
    double wavelength() const;
    // The paddle's transfer function m1 = H/S.
    double transfer() const { return m1_; }
    // Amplitudes of the two harmonics of the paddle displacement (before gain and ramp): S/2
    // and the second-order one (0 at first order).
    double first_amplitude() const { return a1_; }
    double second_amplitude() const { return a2_; }

    // Displacement from the rest position and its rate, at absolute time t.
    double displacement(double t) const;
    double velocity(double t) const;
    // Target progressive wave at distance x in front of the paddle's rest face (first or
    // second order as chosen; no ramp, no evanescent modes: what a gauge far from the
    // paddle sees in steady state).
    double elevation(double t, double x) const;

private:
    // Harmonics and their rate at wave time tau = t - start (no ramp, no gain).
    double harmonics(double tau) const;
    double harmonics_rate(double tau) const;
    RegularWaveParams p_;
    double omega_ = 0, k_ = 0, m1_ = 0, a1_ = 0, a2_ = 0, ramp_time_ = 0;
};

}  // namespace surge::solver
