#include "surge/solver/gauges/gauge_math.hpp"

#include "surge/solver/sph/kernels.hpp"

#include <cmath>
#include <cstdio>

namespace surge::solver {

double GaugeKernel::w(double r) const {
    // The solver's kernels, evaluated in float as in the solver's sums.
    if (kernel == 1) {
        return dim == 2 ? CubicSplineKernel<2>(h).w(float(r)) : CubicSplineKernel<3>(h).w(float(r));
    }
    return dim == 2 ? WendlandKernel<2>(h).w(float(r)) : WendlandKernel<3>(h).w(float(r));
}

std::string outside_domain(const CaseModel& m, const Vec3& p, bool check_z) {
    const Domain& d = m.domain;
    bool in = true;
    for (int a = 0; a < 3; ++a) {
        if ((m.dim == 2 && a == 1) || (!check_z && a == 2)) continue;
        in = in && p[a] >= d.min[a] && p[a] <= d.max[a];
    }
    if (in) return {};
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "(%.9g, %.9g, %.9g) lies outside the case domain [%.9g, %.9g] x [%.9g, %.9g] x "
                  "[%.9g, %.9g]",
                  p.x(), p.y(), p.z(), d.min.x(), d.max.x(), d.min.y(), d.max.y(), d.min.z(),
                  d.max.z());
    return buf;
}

namespace {
double distance(const FluidCloud& c, std::size_t b, int dim, double x, double y, double z) {
    const double dx = x - c.pos[3 * b], dz = z - c.pos[3 * b + 2];
    const double dy = dim == 2 ? 0.0 : y - c.pos[3 * b + 1];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}
}  // namespace

std::vector<std::uint32_t> near_vertical_line(const FluidCloud& c, const GaugeKernel& k, double x,
                                              double y) {
    std::vector<std::uint32_t> out;
    const double s2 = k.support() * k.support();
    for (std::size_t b = 0; b < c.count; ++b) {
        const double dx = x - c.pos[3 * b];
        const double dy = k.dim == 2 ? 0.0 : y - c.pos[3 * b + 1];
        if (dx * dx + dy * dy < s2) out.push_back(static_cast<std::uint32_t>(b));
    }
    return out;
}

double kernel_sum(const FluidCloud& c, const std::vector<std::uint32_t>& near, const GaugeKernel& k,
                  double x, double y, double z) {
    double s = 0;
    const double rs = k.support();
    for (std::uint32_t b : near) {
        if (std::abs(z - c.pos[3 * b + 2]) >= rs) continue;
        const double r = distance(c, b, k.dim, x, y, z);
        if (r < rs) s += c.mass / c.rho[b] * k.w(r);
    }
    return s;
}

std::optional<double> free_surface_elevation(const FluidCloud& c,
                                             const std::vector<std::uint32_t>& near,
                                             const GaugeKernel& k, double x, double y, double z0,
                                             double z1, double dz) {
    if (near.empty() || !(dz > 0) || !(z1 > z0)) return std::nullopt;
    const double thr = surface_threshold(k.dim);
    const long n = static_cast<long>(std::floor((z1 - z0) / dz + 1e-9));
    // From the top down: the first sample at or above the threshold is the highest one.
    double above_z = z0 + n * dz;
    double above_s = kernel_sum(c, near, k, x, y, above_z);
    if (above_s >= thr) return above_z;  // fluid reaches the top of the segment
    for (long i = n - 1; i >= 0; --i) {
        const double zi = z0 + i * dz;
        const double si = kernel_sum(c, near, k, x, y, zi);
        if (si >= thr) return zi + (si - thr) / (si - above_s) * (above_z - zi);
        above_z = zi;
        above_s = si;
    }
    return std::nullopt;
}

std::optional<std::vector<double>> shepard_interpolate(const FluidCloud& c, const float* field,
                                                       int n_comp, const GaugeKernel& k,
                                                       double x, double y, double z) {
    std::vector<double> acc(static_cast<std::size_t>(n_comp), 0.0);
    double wsum = 0;
    const double rs = k.support();
    for (std::size_t b = 0; b < c.count; ++b) {
        const double r = distance(c, b, k.dim, x, y, z);
        if (r >= rs) continue;
        const double wv = c.mass / c.rho[b] * k.w(r);
        wsum += wv;
        for (int q = 0; q < n_comp; ++q) acc[q] += wv * field[n_comp * b + q];
    }
    if (wsum <= 0) return std::nullopt;
    for (double& a : acc) a /= wsum;
    return acc;
}

}  // namespace surge::solver
