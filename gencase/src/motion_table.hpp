// The data file of a file-driven motion (mvrectfile, mvrotfile): read once by gencase, its
// numbers stored in the case, so a run never needs the file.
//
// Format, as DualSPHysics' motion files: one row per time, values separated by spaces,
// tabs, commas or semicolons; blank lines and lines starting with '#' are skipped. Each
// row has at least `fields` values (more are ignored, as DualSPHysics ignores them).
#pragma once

#include <string>
#include <vector>

namespace surge::gencase {

struct MotionTable {
    std::vector<double> time;                 // s, strictly increasing
    std::vector<std::vector<double>> values;  // per row: the wanted columns, in order
};

// Reads `path` (shown as `shown_name` in messages): column `time_col` and the columns of
// `wanted` (0-based) of rows of at least `fields` values. At least two rows, times strictly
// increasing (linear interpolation divides by their difference). Every problem is a
// one-line InputError "FILE:LINE: <element>: what was expected" naming the column.
MotionTable read_motion_table(const std::string& path, const std::string& shown_name,
                              const std::string& element, int fields, int time_col,
                              const std::vector<int>& wanted);

}  // namespace surge::gencase
