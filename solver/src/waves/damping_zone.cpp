#include "surge/solver/waves/damping_zone.hpp"

#include "surge/core/errors.hpp"

#include <algorithm>

namespace surge::solver {

DampingZoneLaw::DampingZoneLaw(const DampingZone& z)
    : DampingLaw("dampingzone", z.redumax, z.overlimit, z.factorxyz), z_(z) {
    const Vec3 span = z.limitmax - z.limitmin;
    length_ = span.norm();
    if (!(length_ > 0)) throw RunError("dampingzone: limitmin and limitmax are the same point");
    if (z.has_domain && (z.domain_xy.size() < 6 || z.domain_xy.size() % 2 != 0))
        throw RunError("dampingzone: the domain polygon needs at least 3 corners");
    if (z.has_domain && z.domain_zmax < z.domain_zmin)
        throw RunError("dampingzone: domain zmax is below zmin");
    n_ = span / length_;
}

// Even-odd rule on the x-y polygon (corners in order, either orientation).
bool DampingZoneLaw::in_domain(const Vec3& r) const {
    if (!z_.has_domain) return true;
    if (r.z() < z_.domain_zmin || r.z() > z_.domain_zmax) return false;
    const auto& q = z_.domain_xy;
    const std::size_t n = q.size() / 2;
    bool inside = false;
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const double xi = q[2 * i], yi = q[2 * i + 1], xj = q[2 * j], yj = q[2 * j + 1];
        if ((yi > r.y()) != (yj > r.y()) && r.x() < (xj - xi) * (r.y() - yi) / (yj - yi) + xi)
            inside = !inside;
    }
    return inside;
}

double DampingZoneLaw::strength(const Vec3& r) const {
    const double d = (r - z_.limitmin).dot(n_);
    if (d <= 0 || d > length_ + z_.overlimit || !in_domain(r)) return 0;
    const double s = std::min(d / length_, 1.0);
    return s * s;
}

}  // namespace surge::solver
