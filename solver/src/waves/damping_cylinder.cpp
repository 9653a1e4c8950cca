#include "surge/solver/waves/damping_cylinder.hpp"

#include "surge/core/errors.hpp"

namespace surge::solver {

DampingCylinderLaw::DampingCylinderLaw(const DampingCylinder& c)
    : DampingLaw("dampingcylinder", c.redumax, c.overlimit, c.factorxyz),
      p1_(c.point1), rmin_(c.radius_min), band_(c.radius_max - c.radius_min) {
    const Vec3 a = c.point2 - c.point1;
    if (!(a.norm() > 0)) throw RunError("dampingcylinder: point1 and point2 are the same point (expected an axis)");
    if (!(c.radius_min >= 0)) throw RunError("dampingcylinder: limitmin radius must not be negative");
    if (!(band_ >= 0)) throw RunError("dampingcylinder: limitmin radius exceeds limitmax radius");
    axis_ = a / a.norm();
}

double DampingCylinderLaw::strength(const Vec3& r) const {
    const Vec3 d = r - p1_;
    const double rho = (d - d.dot(axis_) * axis_).norm();
    const double past = rho - rmin_;
    if (!(past > 0) || past > band_ + overlimit_) return 0;
    const double s = past >= band_ ? 1.0 : past / band_;
    return s * s;
}

}  // namespace surge::solver
