// The data file of a file-driven motion (mvrectfile, mvrotfile): read once by gencase, its
// numbers stored in the case, so a run never needs the file.
//
// Format, as DualSPHysics' motion files: one row per time, values separated by spaces,
// tabs, commas or semicolons; blank lines and lines starting with '#' are skipped. Each
// row has at least `fields` values (more are ignored, as DualSPHysics ignores them).
#pragma once

#include "xml_read.hpp"

#include <array>
#include <string>
#include <vector>

namespace surge::gencase {

// A data file's line as its values (split on spaces, tabs, ',' and ';'), and whether such a
// row is skipped (blank, or a '#' comment), for every data file gencase reads.
std::vector<std::string> split_data_row(const std::string& line);
bool skipped_data_row(const std::vector<std::string>& row);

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

// The rows of a file motion `segment` (mvrectfile and its older names mvfile, mvpredef;
// mvrotfile; mvrotadvfile, mvpathfile), read once for gencase and for surge scale:
// <file name="..."/> relative to the XML's folder (ctx.dir); mvrectfile's columns from
// fields, fieldtime and fieldx/y/z (at least one, each a column of fields), mvrotfile's rows
// "time angle", mvrotadvfile's fieldang1/2/3 (all three), mvpathfile's fieldx/y/z (at least
// one) and fieldang1/2/3. Every problem is a one-line InputError; `element` names the
// segment in the data file's messages.
struct FileMotion {
    std::string path;              // the data file, resolved
    MotionTable table;             // values: the given components in x, y, z order, then the
                                   // three Euler angles; or mvrotfile's angle
    std::array<bool, 3> given{};   // mvrectfile, mvpathfile: which of x, y, z the file gives
};
FileMotion read_file_motion(const xml::Ctx& ctx, const xml::Elem* segment, const std::string& element);

}  // namespace surge::gencase
