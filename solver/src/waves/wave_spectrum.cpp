#include "surge/solver/waves/wave_spectrum.hpp"

#include <cmath>
#include <random>
#include <stdexcept>

namespace surge::solver {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kBandLow = 0.5, kBandHigh = 3.0;   // the band, in units of fp

void check(const SeaState& sea) {
    if (!(sea.hs > 0) || !(sea.tp > 0)) throw std::invalid_argument("the spectrum needs waveheight and waveperiod > 0");
    if (sea.shape == SpectrumShape::Jonswap && !(sea.gamma >= 1))
        throw std::invalid_argument("peakcoef (JONSWAP gamma) must be at least 1");
}

// [0, 1) from one draw; the same sequence on every platform.
double unit(std::mt19937& gen) { return static_cast<double>(gen()) / 4294967296.0; }

double pierson_moskowitz(double hs, double fp, double f) {
    return 5.0 / 16.0 * hs * hs * std::pow(fp, 4) * std::pow(f, -5) * std::exp(-1.25 * std::pow(fp / f, 4));
}

double peak_enhancement(double gamma, double f, double fp) {
    const double sigma = f <= fp ? 0.07 : 0.09, x = f / fp - 1;
    return std::pow(gamma, std::exp(-x * x / (2 * sigma * sigma)));
}

// C(gamma): 1 / (the m0 of S_PM gamma^r in units of Hs^2/16), by Simpson's rule in f/fp over
// (0.2, 10] with 4000 intervals (the integrand is below 1e-20 of its peak under 0.2 and its
// tail beyond 10 holds 6e-5 of m0 for PM, the same for JONSWAP, which differs from PM only
// near the peak; both shared by the ratio, so C is good to ~1e-6).
double jonswap_scale(double gamma) {
    const int n = 4000;
    const double a = 0.2, b = 10, h = (b - a) / n;
    double with = 0, without = 0;
    for (int i = 0; i <= n; ++i) {
        const double x = a + i * h, w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        const double pm = pierson_moskowitz(1, 1, x);
        with += w * pm * peak_enhancement(gamma, x, 1);
        without += w * pm;
    }
    return without / with;
}
}  // namespace

Spectrum::Spectrum(const SeaState& sea) : sea_(sea) {
    check(sea);
    if (sea.shape == SpectrumShape::Jonswap) scale_ = jonswap_scale(sea.gamma);
}

double Spectrum::density(double f) const {
    if (!(f > 0)) return 0;
    const double fp = 1 / sea_.tp, pm = pierson_moskowitz(sea_.hs, fp, f);
    if (sea_.shape == SpectrumShape::PiersonMoskowitz) return pm;
    return scale_ * pm * peak_enhancement(sea_.gamma, f, fp);
}

std::vector<WaveComponent> discretise(const SeaState& sea, int n, SpectrumGrid grid, unsigned seed) {
    const Spectrum spectrum(sea);
    if (n < 1) throw std::invalid_argument("waves (the number of components) must be at least 1");
    const double fp = 1 / sea.tp, f0 = kBandLow * fp, df = (kBandHigh - kBandLow) * fp / n;
    std::mt19937 gen(seed);
    std::vector<WaveComponent> c(static_cast<std::size_t>(n));
    double m0 = 0;
    for (int i = 0; i < n; ++i) {
        WaveComponent& w = c[static_cast<std::size_t>(i)];
        const double where = grid == SpectrumGrid::Random ? unit(gen) : 0.5;
        w.frequency = f0 + (i + where) * df;
        w.phase = 2 * kPi * unit(gen);
        w.amplitude = std::sqrt(2 * spectrum.density(w.frequency) * df);
        m0 += 0.5 * w.amplitude * w.amplitude;
    }
    const double scale = sea.hs / (4 * std::sqrt(m0));
    for (WaveComponent& w : c) w.amplitude *= scale;
    return c;
}

}  // namespace surge::solver
