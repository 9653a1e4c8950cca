#include "surge/post/wave_reflection.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace surge::post {

namespace {
constexpr double kPi = 3.14159265358979323846;

// Unknowns: a mean and a second harmonic (2) per gauge, incident and reflected (2 each).
int unknowns(std::size_t gauges) { return int(3 * gauges) + 4; }

Eigen::VectorXd design_row(std::size_t j, std::size_t n, double x, double t, double w, double k) {
    Eigen::VectorXd r = Eigen::VectorXd::Zero(unknowns(n));
    r(0) = std::cos(w * t - k * x);
    r(1) = std::sin(w * t - k * x);
    r(2) = std::cos(w * t + k * x);
    r(3) = std::sin(w * t + k * x);
    r(4 + 3 * j) = 1;
    r(5 + 3 * j) = std::cos(2 * w * t);
    r(6 + 3 * j) = std::sin(2 * w * t);
    return r;
}

bool in_window(const WaveRecord& g, std::size_t i, double t0, double t1) {
    return i < g.eta.size() && g.t[i] >= t0 && g.t[i] <= t1 && std::isfinite(g.eta[i]);
}
}  // namespace

IncidentReflected separate_incident_reflected(const std::vector<WaveRecord>& g, double period,
                                              double k, double t0, double t1) {
    if (g.size() < 2) throw std::invalid_argument("the separation needs at least 2 gauges");
    bool separable = false;
    for (std::size_t j = 1; j < g.size(); ++j) {
        const double ph = std::fmod(std::abs(k * (g[j].x - g[0].x)), kPi);
        separable = separable || std::min(ph, kPi - ph) >= 0.05 * kPi;
    }
    if (!separable)
        throw std::invalid_argument("gauges k (x_j - x_1) too close to multiples of pi to separate the waves");
    const double w = 2 * kPi / period;
    const int m = unknowns(g.size());
    Eigen::MatrixXd ata = Eigen::MatrixXd::Zero(m, m);
    Eigen::VectorXd atb = Eigen::VectorXd::Zero(m);
    IncidentReflected out;
    for (std::size_t j = 0; j < g.size(); ++j) {
        int count = 0;
        for (std::size_t i = 0; i < g[j].t.size(); ++i) {
            if (!in_window(g[j], i, t0, t1)) continue;
            const Eigen::VectorXd r = design_row(j, g.size(), g[j].x, g[j].t[i], w, k);
            ata.selfadjointView<Eigen::Lower>().rankUpdate(r);
            atb += r * g[j].eta[i];
            ++count;
        }
        if (count < 20) throw std::invalid_argument("fewer than 20 samples of a gauge in the window");
        out.samples += count;
    }
    ata = ata.selfadjointView<Eigen::Lower>();
    const Eigen::VectorXd c = ata.ldlt().solve(atb);
    double ss = 0;
    for (std::size_t j = 0; j < g.size(); ++j)
        for (std::size_t i = 0; i < g[j].t.size(); ++i) {
            if (!in_window(g[j], i, t0, t1)) continue;
            const double e = g[j].eta[i] - design_row(j, g.size(), g[j].x, g[j].t[i], w, k).dot(c);
            ss += e * e;
        }
    out.k = k;
    out.incident = std::hypot(c(0), c(1));
    out.reflected = std::hypot(c(2), c(3));
    out.coefficient = out.reflected / out.incident;
    out.rms_residual = std::sqrt(ss / out.samples);
    return out;
}

IncidentReflected fit_wavenumber(const std::vector<WaveRecord>& g, double period, double k_guess,
                                 double t0, double t1) {
    if (g.size() < 3) throw std::invalid_argument("fitting the wavenumber needs at least 3 gauges");
    // A grid fine enough to bracket the minimum, then golden-section refinement.
    auto residual = [&](double k) { return separate_incident_reflected(g, period, k, t0, t1).rms_residual; };
    const int n = 120;
    double best = 0.7 * k_guess, rbest = 1e300;
    for (int i = 0; i <= n; ++i) {
        const double k = k_guess * (0.7 + 0.6 * i / n);
        const double r = residual(k);
        if (r < rbest) { rbest = r; best = k; }
    }
    double a = best - 0.005 * k_guess, b = best + 0.005 * k_guess;
    const double phi = 0.5 * (std::sqrt(5.0) - 1);
    double c = b - phi * (b - a), d = a + phi * (b - a), rc = residual(c), rd = residual(d);
    for (int it = 0; it < 60; ++it) {
        if (rc < rd) { b = d; d = c; rd = rc; c = b - phi * (b - a); rc = residual(c); }
        else { a = c; c = d; rc = rd; d = a + phi * (b - a); rd = residual(d); }
    }
    return separate_incident_reflected(g, period, 0.5 * (a + b), t0, t1);
}

double mean_wave_height(const WaveRecord& g, double t0, double t1) {
    std::vector<double> e;
    for (std::size_t i = 0; i < g.t.size(); ++i)
        if (in_window(g, i, t0, t1)) e.push_back(g.eta[i]);
    if (e.size() < 3) return 0;
    double mean = 0;
    for (double v : e) mean += v;
    mean /= double(e.size());
    double sum = 0, hi = -1e300, lo = 1e300;
    int waves = 0;
    bool started = false;
    for (std::size_t i = 1; i < e.size(); ++i) {
        if (e[i - 1] < mean && e[i] >= mean) {   // an up-crossing ends one wave, starts the next
            if (started) {
                sum += hi - lo;
                ++waves;
            }
            started = true;
            hi = -1e300;
            lo = 1e300;
        }
        hi = std::max(hi, e[i]);
        lo = std::min(lo, e[i]);
    }
    return waves ? sum / waves : 0;
}

}  // namespace surge::post
