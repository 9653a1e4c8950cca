#include "surge/solver/waves/irregular_paddle.hpp"

#include "surge/solver/waves/regular_paddle.hpp"   // dispersion_wavenumber

#include <cmath>
#include <stdexcept>

namespace surge::solver {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

IrregularPaddle::IrregularPaddle(std::vector<WaveComponent> sea, const IrregularWaveParams& p)
    : sea_(std::move(sea)), p_(p) {
    if (!(p.depth > 0) || !(p.gravity > 0)) throw std::invalid_argument("irregular waves need depth and gravity > 0");
    if (sea_.empty()) throw std::invalid_argument("irregular waves need at least one component");
    if (p.ramp_time < 0 || p.duration < 0 || p.serieini < 0)
        throw std::invalid_argument("ramptime, serieini and duration must not be negative");
    check_paddle_shape(p.shape, p.depth);
    for (const WaveComponent& w : sea_) {
        const double om = 2 * kPi * w.frequency, k = dispersion_wavenumber(om, p.depth, p.gravity);
        omega_.push_back(om);
        k_.push_back(k);
        s_.push_back(w.amplitude / paddle_transfer(p.shape, k, p.depth));
    }
    t0_ = p.serieini;
    if (p.autofit) {
        // The first sign change of X after serieini, searched over two of the longest
        // component's periods in steps of 1/200 of one, then located by bisection to 1e-12 s.
        double fmin = sea_[0].frequency;
        for (const WaveComponent& w : sea_) fmin = std::min(fmin, w.frequency);
        const double step = 0.01 / (2 * fmin), end = p.serieini + 2 / fmin;
        double a = p.serieini, xa = series(a);
        for (double b = a + step; xa != 0 && b <= end; a = b, b += step) {
            const double xb = series(b);
            if ((xa < 0) == (xb < 0) && xb != 0) {
                xa = xb;
                continue;
            }
            for (int it = 0; it < 200 && b - a > 1e-12; ++it) {
                const double m = 0.5 * (a + b), xm = series(m);
                if ((xm < 0) == (xa < 0) && xm != 0) a = m, xa = xm;
                else b = m;
            }
            a = b;
            break;
        }
        t0_ = a;
    }
}

double IrregularPaddle::series(double tau) const {
    double x = 0;
    for (std::size_t i = 0; i < sea_.size(); ++i) x += s_[i] * std::sin(omega_[i] * tau + sea_[i].phase);
    return x;
}

double IrregularPaddle::series_rate(double tau) const {
    double v = 0;
    for (std::size_t i = 0; i < sea_.size(); ++i) v += s_[i] * omega_[i] * std::cos(omega_[i] * tau + sea_[i].phase);
    return v;
}

double IrregularPaddle::displacement(double t) const {
    double tau = t - p_.start;
    if (tau <= 0) return 0;
    if (p_.duration > 0 && tau > p_.duration) tau = p_.duration;
    const double ramp = tau < p_.ramp_time ? tau / p_.ramp_time : 1.0;
    return p_.gain * ramp * series(t0_ + tau);
}

double IrregularPaddle::velocity(double t) const {
    const double tau = t - p_.start;
    if (tau <= 0 || (p_.duration > 0 && tau >= p_.duration)) return 0;
    if (tau < p_.ramp_time) return p_.gain * (series(t0_ + tau) + tau * series_rate(t0_ + tau)) / p_.ramp_time;
    return p_.gain * series_rate(t0_ + tau);
}

double IrregularPaddle::elevation(double t, double x) const {
    const double tau = t - p_.start + t0_;
    double eta = 0;
    for (std::size_t i = 0; i < sea_.size(); ++i)
        eta += sea_[i].amplitude * std::cos(omega_[i] * tau + sea_[i].phase - k_[i] * x);
    return eta;
}

}  // namespace surge::solver
