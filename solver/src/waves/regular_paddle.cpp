#include "surge/solver/waves/regular_paddle.hpp"

#include <cmath>
#include <stdexcept>

namespace surge::solver {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double dispersion_wavenumber(double omega, double depth, double gravity) {
    // Eckart's k0 d = w^2 d / (g sqrt(tanh(w^2 d / g))) is within 5 % everywhere; Newton on
    // f(k) = g k tanh(kd) - w^2 (f convex and increasing for k > 0) converges from it.
    const double y = omega * omega * depth / gravity;
    double k = y / std::sqrt(std::tanh(y)) / depth;
    for (int it = 0; it < 50; ++it) {
        const double th = std::tanh(k * depth);
        const double f = gravity * k * th - omega * omega;
        const double df = gravity * (th + k * depth * (1 - th * th));
        const double dk = f / df;
        k -= dk;
        if (std::abs(dk) <= 1e-15 * k) break;
    }
    return k;
}

RegularPaddle::RegularPaddle(const RegularWaveParams& p) : p_(p) {
    if (!(p.depth > 0) || !(p.height > 0) || !(p.period > 0) || !(p.gravity > 0))
        throw std::invalid_argument("regular wave needs depth, waveheight, waveperiod and gravity > 0");
    if (p.order != 1 && p.order != 2) throw std::invalid_argument("waveorder must be 1 or 2");
    if (p.shape.flap && p.order != 1) throw std::invalid_argument("a flap makes first-order waves only");
    check_paddle_shape(p.shape, p.depth);
    if (p.ramp_periods < 0 || p.duration < 0)
        throw std::invalid_argument("ramp and duration must not be negative");
    omega_ = 2 * kPi / p.period;
    k_ = dispersion_wavenumber(omega_, p.depth, p.gravity);
    const double kd = k_ * p.depth, s = std::sinh(kd), c = std::cosh(kd);
    m1_ = paddle_transfer(p.shape, k_, p.depth);
    a1_ = 0.5 * p.height / m1_;
    if (p.order == 2)
        a2_ = p.height * p.height / (32 * p.depth) * (3 * c / (s * s * s) - 2 / m1_);
    ramp_time_ = p.ramp_periods * p.period;
}

double RegularPaddle::wavelength() const { return 2 * kPi / k_; }

double RegularPaddle::harmonics(double tau) const {
    const double th = omega_ * tau + p_.phase;
    return a1_ * std::sin(th) + a2_ * std::sin(2 * th);
}

double RegularPaddle::harmonics_rate(double tau) const {
    const double th = omega_ * tau + p_.phase;
    return omega_ * (a1_ * std::cos(th) + 2 * a2_ * std::cos(2 * th));
}

double RegularPaddle::displacement(double t) const {
    double tau = t - p_.start;
    if (tau <= 0) return 0;
    if (p_.duration > 0 && tau > p_.duration) tau = p_.duration;
    const double ramp = tau < ramp_time_ ? tau / ramp_time_ : 1.0;
    return p_.gain * ramp * harmonics(tau);
}

double RegularPaddle::velocity(double t) const {
    const double tau = t - p_.start;
    if (tau <= 0 || (p_.duration > 0 && tau >= p_.duration)) return 0;
    if (tau < ramp_time_)
        return p_.gain * (harmonics(tau) + tau * harmonics_rate(tau)) / ramp_time_;
    return p_.gain * harmonics_rate(tau);
}

double RegularPaddle::elevation(double t, double x) const {
    const double th = omega_ * (t - p_.start) + p_.phase - k_ * x;
    double eta = 0.5 * p_.height * std::cos(th);
    if (p_.order == 2) {
        const double kd = k_ * p_.depth, s = std::sinh(kd);
        eta += k_ * p_.height * p_.height / 16 * std::cosh(kd) * (2 + std::cosh(2 * kd)) /
               (s * s * s) * std::cos(2 * th);
    }
    return eta;
}

}  // namespace surge::solver
