#include "surge/solver/waves/damping_box.hpp"

#include "surge/core/errors.hpp"

#include <algorithm>

namespace surge::solver {

namespace {
bool all_le(const Vec3& a, const Vec3& b) { return a.x() <= b.x() && a.y() <= b.y() && a.z() <= b.z(); }
}  // namespace

DampingBoxLaw::DampingBoxLaw(const DampingBox& b)
    : DampingLaw("dampingbox", b.redumax, b.overlimit, b.factorxyz),
      min_lo_(b.limitmin_ini), min_hi_(b.limitmin_end), max_lo_(b.limitmax_ini), max_hi_(b.limitmax_end) {
    if (!all_le(min_lo_, min_hi_)) throw RunError("dampingbox: limitmin's pointini exceeds its pointend");
    if (!all_le(max_lo_, max_hi_)) throw RunError("dampingbox: limitmax's pointini exceeds its pointend");
    if (!all_le(max_lo_, min_lo_) || !all_le(min_hi_, max_hi_))
        throw RunError("dampingbox: the limitmin box is not inside the limitmax box");
    const bool lo_on[3] = {b.left, b.front, b.bottom};
    const bool hi_on[3] = {b.right, b.back, b.top};
    if (!(b.left || b.right || b.front || b.back || b.bottom || b.top))
        throw RunError("dampingbox: no direction is active");
    over_lo_ = max_lo_ - Vec3::Constant(b.overlimit);
    over_hi_ = max_hi_ + Vec3::Constant(b.overlimit);
    for (int k = 0; k < 3; ++k) {
        // An inactive side ends the absorber at the inner box's face.
        if (!lo_on[k]) max_lo_[k] = over_lo_[k] = min_lo_[k];
        if (!hi_on[k]) max_hi_[k] = over_hi_[k] = min_hi_[k];
        width_lo_[k] = min_lo_[k] - max_lo_[k];
        width_hi_[k] = max_hi_[k] - min_hi_[k];
    }
}

bool DampingBoxLaw::inside(const Vec3& r, const Vec3& lo, const Vec3& hi) { return all_le(lo, r) && all_le(r, hi); }

double DampingBoxLaw::strength(const Vec3& r) const {
    if (!inside(r, over_lo_, over_hi_) || inside(r, min_lo_, min_hi_)) return 0;
    double s = 1;   // the overlimit shell
    if (inside(r, max_lo_, max_hi_)) {
        s = 0;
        for (int k = 0; k < 3; ++k) {
            if (width_hi_[k] > 0) s = std::max(s, (r[k] - min_hi_[k]) / width_hi_[k]);
            if (width_lo_[k] > 0) s = std::max(s, (min_lo_[k] - r[k]) / width_lo_[k]);
        }
    }
    return s * s;
}

}  // namespace surge::solver
