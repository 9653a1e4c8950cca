// Passive wave absorption around an axis (execution/special/damping/dampingcylinder), as
// DualSPHysics 5 defines it (waves/damping_law.hpp for the reduction itself): with rho the
// particle's distance from the (unbounded) line through point1 and point2,
//     s = min((rho - radius_min) / (radius_max - radius_min), 1)
// for radius_min < rho <= radius_max + overlimit, and no damping elsewhere. Inside
// radius_min the fluid is free; the absorber is the annulus outside it (a round basin's rim).
#pragma once

#include "surge/solver/waves/damping_law.hpp"

namespace surge::solver {

class DampingCylinderLaw : public DampingLaw {
public:
    // Throws RunError when point1 == point2, radius_min > radius_max, radius_min < 0, or
    // redumax or overlimit is negative.
    explicit DampingCylinderLaw(const DampingCylinder& c);
    double strength(const Vec3& r) const override;

private:
    Vec3 p1_, axis_;            // a point of the axis and its unit direction
    double rmin_, band_;        // radius_min and radius_max - radius_min
};

}  // namespace surge::solver
