// Passive wave absorption around a box (execution/special/damping/dampingbox), as
// DualSPHysics 5 defines it (waves/damping_law.hpp for the reduction itself). Two nested
// boxes: nothing is damped inside the inner one (limitmin); on each active side
// (left/right -x/+x, front/back -y/+y, bottom/top -z/+z) the damping grows across the band
// up to the outer box (limitmax), where it is full, and stays full for `overlimit` beyond it.
// With w_k the band's width on side k (the gap between the two boxes' faces) and p_k how far
// the particle is past the inner face, s = max_k p_k / w_k over the active sides (the
// deepest side wins at a corner; sides with no gap are skipped), and s = 1 in the overlimit
// shell. An inactive side is closed at the inner box: fluid beyond it is not damped.
#pragma once

#include "surge/solver/waves/damping_law.hpp"

#include <array>

namespace surge::solver {

class DampingBoxLaw : public DampingLaw {
public:
    // Throws RunError when a box's pointini exceeds its pointend, the inner box is not inside
    // the outer one, no side is active, or redumax or overlimit is negative.
    explicit DampingBoxLaw(const DampingBox& b);
    double strength(const Vec3& r) const override;

private:
    static bool inside(const Vec3& r, const Vec3& lo, const Vec3& hi);
    Vec3 min_lo_, min_hi_, max_lo_, max_hi_, over_lo_, over_hi_;
    std::array<double, 3> width_lo_{}, width_hi_{};   // 0: the side is not damped
};

}  // namespace surge::solver
