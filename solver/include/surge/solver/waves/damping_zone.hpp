// Passive wave absorption (execution/special/damping/dampingzone), as DualSPHysics defines
// it (Altomare et al. 2017, Coastal Eng. 127, eq. 12): after every step the velocity of each
// fluid particle in the zone is reduced,
//     v_c <- v_c (1 - dt redumax s^2 f_c),   s = min(d / L, 1),
// where d = (r - limitmin) . n is the distance past the plane through limitmin normal to
// n = (limitmax - limitmin) / L, L = |limitmax - limitmin|, and f_c = factorxyz. The
// reduction grows quadratically from 0 at limitmin to redumax at limitmax and stays
// there for `overlimit` beyond it; particles before limitmin or beyond limitmax + overlimit
// are not touched. The factor is kept in [0, 1], so a long step stops a particle instead
// of reversing it. With a domain, only particles inside the prism (polygon in x-y,
// zmin <= z <= zmax) are damped.
#pragma once

#include "surge/core/case_model.hpp"

namespace surge::solver {

class DampingZoneLaw {
public:
    // Throws RunError when limitmin == limitmax, redumax or overlimit is negative, or the
    // domain polygon has fewer than 3 corners or zmax < zmin.
    explicit DampingZoneLaw(const DampingZone& z);
    // The factor multiplying each velocity component of a fluid particle at r after a step
    // of dt; (1, 1, 1) outside the zone.
    Vec3 velocity_factor(const Vec3& r, double dt) const;
    // s^2 of the law at r (0 outside): the fraction of redumax that applies there.
    double strength(const Vec3& r) const;

private:
    bool in_domain(const Vec3& r) const;
    DampingZone z_;
    Vec3 n_{1, 0, 0};
    double length_ = 1;
};

}  // namespace surge::solver
