// VectorSeries::at: DualSPHysics' piecewise-linear reading of a time list (vector_series.hpp).
#include "surge/core/vector_series.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace surge {

Eigen::Vector3d VectorSeries::at(double t) const {
    if (time.empty()) return Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    if (t <= time.front()) return value.front();
    if (t >= time.back()) return value.back();
    // The first row at or after t. At a row's own time its value holds, the first of a time
    // given twice (DualSPHysics' FindTime); just after it, the interval from the last row of
    // that time (the jump).
    const std::size_t next = std::size_t(std::lower_bound(time.begin(), time.end(), t) - time.begin());
    if (time[next] == t) return value[next];
    const std::size_t prev = next - 1;
    const double f = (t - time[prev]) / (time[next] - time[prev]);
    Eigen::Vector3d v;
    for (int c = 0; c < 3; ++c) {
        const double a = value[prev][c], b = value[next][c];
        v[c] = std::isnan(a) ? a : std::isnan(b) ? a : a + (b - a) * f;
    }
    return v;
}

}  // namespace surge
