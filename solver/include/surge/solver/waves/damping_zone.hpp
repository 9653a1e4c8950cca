// Passive wave absorption between two planes (execution/special/damping/dampingzone), as
// DualSPHysics defines it (waves/damping_law.hpp for the reduction itself):
//     s = min(d / L, 1),
// where d = (r - limitmin) . n is the distance past the plane through limitmin normal to
// n = (limitmax - limitmin) / L, L = |limitmax - limitmin|. The reduction grows
// quadratically from 0 at limitmin to redumax at limitmax and stays there for `overlimit`
// beyond it; particles before limitmin or beyond limitmax + overlimit are not touched. With
// a domain, only particles inside the prism (polygon in x-y, zmin <= z <= zmax) are damped.
#pragma once

#include "surge/solver/waves/damping_law.hpp"

namespace surge::solver {

class DampingZoneLaw : public DampingLaw {
public:
    // Throws RunError when limitmin == limitmax, redumax or overlimit is negative, or the
    // domain polygon has fewer than 3 corners or zmax < zmin.
    explicit DampingZoneLaw(const DampingZone& z);
    double strength(const Vec3& r) const override;

private:
    bool in_domain(const Vec3& r) const;
    DampingZone z_;
    Vec3 n_{1, 0, 0};
    double length_ = 1;
};

}  // namespace surge::solver
