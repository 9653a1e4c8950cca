// Where particle shifting applies (execution/special/shifting/shiftingzone, DualSPHysics'
// JSphShiftingZone): a fluid particle is shifted only inside one of the case's zones, or
// everywhere when there are none.
//
// A zone is the parallelepiped origin + a ex + b ey + c ez with a, b, c in [0, 1]. As in
// DualSPHysics, a zone whose edges lie along the axes is tested by its min-max box (bounds
// included); another by its coordinates (a, b, c), solved once per zone. Two readings of
// Surge's own, more lenient than DualSPHysics': in 2-D only x and z count (ex and ez span
// the zone in the x-z plane, whatever ey and the particle's y; DualSPHysics also tests y),
// and a negative size spans the box on the other side of its corner (DualSPHysics' box is
// then empty).
#pragma once

#include "surge/core/case_model.hpp"

#include <Eigen/LU>

#include <vector>

namespace surge::solver {

template <int D>
class ShiftingZones {
public:
    ShiftingZones() = default;
    explicit ShiftingZones(const std::vector<ShiftingZone>& zones) {
        for (const ShiftingZone& z : zones) {
            Zone k;
            k.origin = z.origin;
            k.aligned = is_aligned(z);
            if (k.aligned) {
                const Vec3 far = z.origin + z.ex + z.ey + z.ez;
                k.lo = z.origin.cwiseMin(far), k.hi = z.origin.cwiseMax(far);
            } else {
                Eigen::Matrix3d m;
                m << z.ex, z.ey, z.ez;
                if (D == 2) m.col(1) = Vec3(0, 1, 0);   // the x-z plane: y does not count
                k.to_coords = m.inverse();
            }
            zones_.push_back(k);
        }
    }

    bool everywhere() const { return zones_.empty(); }

    bool contains(const Vec3& p) const {
        if (zones_.empty()) return true;
        for (const Zone& z : zones_) {
            if (z.aligned) {
                bool in = true;
                for (int c = 0; c < 3; ++c)
                    if (!(D == 2 && c == 1)) in = in && p[c] >= z.lo[c] && p[c] <= z.hi[c];
                if (in) return true;
            } else {
                Vec3 d = p - z.origin;
                if (D == 2) d.y() = 0;
                const Vec3 abc = z.to_coords * d;
                bool in = true;
                for (int c = 0; c < 3; ++c)
                    if (!(D == 2 && c == 1)) in = in && abc[c] >= 0 && abc[c] <= 1;
                if (in) return true;
            }
        }
        return false;
    }

    // Whether the zone's edges run along the axes (tested by its box).
    static bool is_aligned(const ShiftingZone& z) {
        return z.ex.y() == 0 && z.ex.z() == 0 && z.ey.x() == 0 && z.ey.z() == 0 && z.ez.x() == 0 && z.ez.y() == 0;
    }

private:
    struct Zone {
        bool aligned = true;
        Vec3 origin{0, 0, 0}, lo{0, 0, 0}, hi{0, 0, 0};
        Eigen::Matrix3d to_coords = Eigen::Matrix3d::Identity();
    };
    std::vector<Zone> zones_;
};

}  // namespace surge::solver
