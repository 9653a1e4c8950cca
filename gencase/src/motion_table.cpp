#include "motion_table.hpp"

#include "surge/core/errors.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace surge::gencase {

std::vector<std::string> split_data_row(const std::string& line) {
    std::string t = line;
    for (char& c : t)
        if (c == ',' || c == ';' || c == '\t' || c == '\r') c = ' ';
    std::istringstream in(t);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

bool skipped_data_row(const std::vector<std::string>& row) { return row.empty() || row[0][0] == '#'; }

MotionTable read_motion_table(const std::string& path, const std::string& shown_name,
                              const std::string& element, int fields, int time_col,
                              const std::vector<int>& wanted) {
    std::ifstream in(path);
    if (!in) throw InputError(shown_name, 0, element, "cannot open the motion data file");
    MotionTable t;
    int line_no = 0;
    auto fail = [&](const std::string& why) { throw InputError(shown_name, line_no, element, why); };
    auto number = [&](const std::vector<std::string>& row, int col) {
        char* end = nullptr;
        const double v = std::strtod(row[std::size_t(col)].c_str(), &end);
        if (end != row[std::size_t(col)].c_str() + row[std::size_t(col)].size() || !std::isfinite(v))
            fail("column " + std::to_string(col) + " is '" + shown(row[std::size_t(col)], 40) +
                 "', expected a finite number (a header line must start with #)");
        return v;
    };
    for (std::string line; std::getline(in, line);) {
        ++line_no;
        const std::vector<std::string> row = split_data_row(line);
        if (skipped_data_row(row)) continue;
        if (int(row.size()) < fields)
            fail("a row of " + std::to_string(row.size()) + " values, expected fields=" +
                 std::to_string(fields));
        const double time = number(row, time_col);
        if (!t.time.empty() && !(time > t.time.back()))
            fail("time " + shown(row[std::size_t(time_col)], 40) +
                 " is not after the previous row's (times must increase)");
        t.time.push_back(time);
        std::vector<double> v;
        for (int c : wanted) v.push_back(number(row, c));
        t.values.push_back(std::move(v));
    }
    if (in.bad()) fail("read error");
    if (t.time.size() < 2) {
        line_no = 0;
        fail("has " + std::to_string(t.time.size()) + " data rows, expected at least two times");
    }
    return t;
}

FileMotion read_file_motion(const xml::Ctx& ctx, const xml::Elem* segment, const std::string& element) {
    using namespace xml;
    const Elem* f = req_child(ctx, segment, "file");
    if (!has_attr(f, "name")) fail(ctx, f, "missing attribute name (the motion data file)");
    std::filesystem::path p = attr_str(f, "name");
    if (p.is_relative()) p = std::filesystem::path(ctx.dir) / p;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(p, ec))
        fail(ctx, f, "motion data file '" + shown(p.string()) + "' does not exist or is not a file");
    FileMotion fm;
    fm.path = p.string();
    if (!std::strcmp(segment->Name(), "mvrotfile")) {
        fm.table = read_motion_table(fm.path, fm.path, element, 2, 0, {1});
        return fm;
    }
    if (!has_attr(f, "fields") || !has_attr(f, "fieldtime"))
        fail(ctx, f, "needs fields (values per row) and fieldtime (the time's column)");
    const int fields = attr_int(ctx, f, "fields", 0);
    auto column = [&](const char* name) {
        const int c = attr_int(ctx, f, name, -1);
        if (has_attr(f, name) && (c < 0 || c >= fields))
            fail(ctx, f, std::string(name) + "=" + std::to_string(c) + " is not a column of fields=" +
                             std::to_string(fields) + " (columns count from 0)");
        return c;
    };
    const int ct = column("fieldtime");
    std::vector<int> wanted;
    const bool euler = !std::strcmp(segment->Name(), "mvrotadvfile") || !std::strcmp(segment->Name(), "mvpathfile");
    if (std::strcmp(segment->Name(), "mvrotadvfile")) {
        const char* names[3] = {"fieldx", "fieldy", "fieldz"};
        for (int a = 0; a < 3; ++a) {
            const int c = column(names[a]);
            fm.given[a] = c >= 0;
            if (c >= 0) wanted.push_back(c);
        }
        if (wanted.empty()) fail(ctx, f, "needs at least one of fieldx, fieldy, fieldz");
    }
    if (euler) {
        for (const char* name : {"fieldang1", "fieldang2", "fieldang3"}) {
            const int c = column(name);
            if (c < 0) fail(ctx, f, std::string("needs ") + name + " (the column of an Euler angle; all three are needed)");
            wanted.push_back(c);
        }
    }
    fm.table = read_motion_table(fm.path, fm.path, element, fields, ct, wanted);
    return fm;
}

}  // namespace surge::gencase
