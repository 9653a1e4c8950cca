// VectorSeries: DualSPHysics' reading of a floating body's time lists (JLinearValue), on the
// list of GenCase's case template (casedef/floatings/floating mkbound="9": a jump at 0.1 s,
// "none" components).
#include "surge/core/vector_series.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using surge::VectorSeries;
using V = Eigen::Vector3d;

namespace {
const double none = std::numeric_limits<double>::quiet_NaN();

VectorSeries template_linearvel() {  // <vel time="0" x="0" z="0"/> ... (y absent: none)
    VectorSeries s;
    s.time = {0, 0.1, 0.1, 0.3};
    s.value = {V(0, none, 0), V(1, none, 11), V(2, none, 22), V(3, none, 33)};
    return s;
}
}  // namespace

TEST(VectorSeries, InterpolatesLinearlyAndHoldsOutsideTheList) {
    const VectorSeries s = template_linearvel();
    EXPECT_DOUBLE_EQ(s.at(0.05).x(), 0.5);
    EXPECT_DOUBLE_EQ(s.at(0.05).z(), 5.5);
    EXPECT_DOUBLE_EQ(s.at(0.2).x(), 2.5);
    EXPECT_DOUBLE_EQ(s.at(0.2).z(), 27.5);
    EXPECT_EQ(s.at(-1).x(), 0.0);   // before the first time: the first value
    EXPECT_EQ(s.at(5).z(), 33.0);   // after the last: the last
    EXPECT_TRUE(std::isnan(s.at(0.2).y()));
}

TEST(VectorSeries, ATimeGivenTwiceIsAJump) {
    const VectorSeries s = template_linearvel();
    EXPECT_NEAR(s.at(0.1 - 1e-9).x(), 1.0, 1e-7);
    EXPECT_EQ(s.at(0.1).x(), 1.0);   // at the repeated time the first value (DualSPHysics' FindTime),
    EXPECT_NEAR(s.at(0.1 + 1e-9).x(), 2.0, 1e-7);   // just after it the second
}

TEST(VectorSeries, NoneStartsWhereGivenAndTheLastValueHoldsUpToIt) {
    // GenCase's template, angularvel of mkbound 9: y none, 1, 2, none.
    VectorSeries s;
    s.time = {0, 0.02, 0.04, 0.08};
    s.value = {V(10, none, 0), V(11, 1, none), V(12, 2, none), V(13, none, 4)};
    EXPECT_TRUE(std::isnan(s.at(0.01).y()));   // from a none: none
    EXPECT_DOUBLE_EQ(s.at(0.03).y(), 1.5);
    EXPECT_EQ(s.at(0.06).y(), 2.0);            // towards a none: the earlier value holds
    EXPECT_EQ(s.at(0.01).z(), 0.0);            // 0 towards none
    EXPECT_TRUE(std::isnan(s.at(0.05).z()));
    EXPECT_DOUBLE_EQ(s.at(0.06).x(), 12.5);
    EXPECT_TRUE(std::isnan(VectorSeries{}.at(1).x()));
}
