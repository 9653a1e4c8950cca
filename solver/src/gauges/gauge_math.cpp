#include "surge/solver/gauges/gauge_math.hpp"

#include "surge/solver/sph/kernels.hpp"

#include <algorithm>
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

bool segment_meets_domain(const CaseModel& m, const Vec3& a, const Vec3& b) {
    // Clip the parameter range [0, 1] of a + t (b - a) slab by slab.
    double t0 = 0, t1 = 1;
    for (int ax = 0; ax < 3; ++ax) {
        if (m.dim == 2 && ax == 1) continue;
        const double lo = m.domain.min[ax], hi = m.domain.max[ax], d = b[ax] - a[ax];
        if (d == 0) {
            if (a[ax] < lo || a[ax] > hi) return false;
            continue;
        }
        double ta = (lo - a[ax]) / d, tb = (hi - a[ax]) / d;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
    }
    return true;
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

long swl_steps(double length, double pointdp) {
    if (!(length > 0) || !(pointdp > 0)) return 0;
    long n = static_cast<long>(std::floor(length / pointdp));
    if (length - n * pointdp >= 0.1 * pointdp) ++n;
    return std::max(n, 1L);
}

std::vector<std::uint32_t> near_segment(const FluidCloud& c, const GaugeKernel& k, const Vec3& a,
                                        const Vec3& b) {
    std::vector<std::uint32_t> out;
    const double s2 = k.support() * k.support();
    Vec3 ab = b - a;
    if (k.dim == 2) ab.y() = 0;
    const double len2 = ab.squaredNorm();
    for (std::size_t i = 0; i < c.count; ++i) {
        Vec3 ap(c.pos[3 * i] - a.x(), c.pos[3 * i + 1] - a.y(), c.pos[3 * i + 2] - a.z());
        if (k.dim == 2) ap.y() = 0;
        const double t = len2 > 0 ? std::clamp(ap.dot(ab) / len2, 0.0, 1.0) : 0.0;
        if ((ap - t * ab).squaredNorm() < s2) out.push_back(static_cast<std::uint32_t>(i));
    }
    return out;
}

Vec3 swl_point(const FluidCloud& c, const std::vector<std::uint32_t>& near, const GaugeKernel& k,
               const Vec3& point0, const Vec3& point2, double pointdp, double threshold) {
    const long n = swl_steps((point2 - point0).norm(), pointdp);
    const Vec3 step = n > 0 ? Vec3((point2 - point0) / double(n)) : Vec3::Zero();
    // The near particles ordered by how far along the line they project (in the x-z plane
    // in 2-D), so that each sample sums only the window within the support of it: a long
    // horizontal line has many near particles, a sample sees only a few of them.
    Vec3 axis = point2 - point0;
    if (k.dim == 2) axis.y() = 0;
    const double axis_len = axis.norm();
    if (axis_len > 0) axis /= axis_len;
    std::vector<std::pair<double, std::uint32_t>> along;
    along.reserve(near.size());
    for (std::uint32_t b : near) {
        const Vec3 r(c.pos[3 * b] - point0.x(), c.pos[3 * b + 1] - point0.y(), c.pos[3 * b + 2] - point0.z());
        along.emplace_back(axis_len > 0 ? r.dot(axis) : 0.0, b);
    }
    std::sort(along.begin(), along.end());
    std::vector<std::uint32_t> window;
    std::size_t lo = 0, hi = 0;
    bool seen_water = false;
    double wet_s = 0;   // S at the previous sample, which had water
    for (long i = 0; i <= n; ++i) {
        const Vec3 p = point0 + double(i) * step;
        const double d = n > 0 ? axis_len * double(i) / double(n) : 0.0;
        while (lo < along.size() && along[lo].first < d - k.support()) ++lo;
        hi = std::max(hi, lo);
        while (hi < along.size() && along[hi].first <= d + k.support()) ++hi;
        window.clear();
        for (std::size_t j = lo; j < hi; ++j) window.push_back(along[j].second);
        const double s = kernel_sum(c, window, k, p.x(), p.y(), p.z());
        if (s > threshold) {
            seen_water = true;
            wet_s = s;
        } else if (seen_water) {
            // S falls from wet_s at sample i-1 to s here: where it crosses the threshold.
            return p - step + (wet_s - threshold) / (wet_s - s) * step;
        }
    }
    return seen_water ? point2 : point0;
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

double max_fluid_z(const FluidCloud& c, int dim, const Vec3& bottom, double top, double radius) {
    double z = bottom.z();
    for (std::size_t i = 0; i < c.count; ++i) {
        const double* p = c.pos + 3 * i;
        const double dx = p[0] - bottom.x(), dy = dim == 2 ? 0.0 : p[1] - bottom.y();
        if (dx * dx + dy * dy <= radius * radius && p[2] >= bottom.z() && p[2] <= top)
            z = std::max(z, p[2]);
    }
    return z;
}

}  // namespace surge::solver
