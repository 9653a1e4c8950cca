// A vector quantity given at a list of times (a floating body's imposed velocity or external
// force, casedef/floatings/floating linearvel, angularvel, linearforce, angularforce), read as
// DualSPHysics 5.4 reads such lists (its JLinearValue):
//  - linear interpolation between the two given times around t;
//  - before the first time the first value, after the last time the last one;
//  - a time given twice is a jump: at that time the first value, just after it the second;
//  - a component may be "none" (stored as NaN): where the earlier of the two values is
//    none the result is none; where only the later one is, the earlier value holds.
// No values at all: none in every component.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace surge {

struct VectorSeries {
    std::vector<double> time;           // s, non-decreasing
    std::vector<Eigen::Vector3d> value; // one per time; NaN components are "none"

    bool empty() const { return time.empty(); }
    // The value at time t, NaN in the components that are none there.
    Eigen::Vector3d at(double t) const;
};

}  // namespace surge
