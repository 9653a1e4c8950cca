// Reading a floating body's time lists (floating_series.hpp).
#include "floating_series.hpp"

#include "motion_table.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>

namespace surge::gencase {
using namespace xml;

namespace {
constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

bool is_none(std::string v) {
    for (char& c : v) c = char(std::tolower(static_cast<unsigned char>(c)));
    return v == "none";
}

// Times may repeat (a jump) but never decrease: each new time against the last.
std::string order_problem(const VectorSeries& s, double t, const std::string& text) {
    if (!s.time.empty() && t < s.time.back())
        return "time " + shown(text, 40) + " is before the previous row's (times must not decrease)";
    return "";
}

VectorSeries read_file(const Ctx& ctx, const Elem* e, const std::string& name) {
    namespace fs = std::filesystem;
    const fs::path path = fs::path(name).is_absolute() ? fs::path(name) : fs::path(ctx.dir) / name;
    std::ifstream in(path);
    if (!in) fail(ctx, e, "cannot open file=\"" + shown(name) + "\" (looked for " + path.string() + ")");
    const std::string element = std::string(e->Name()) + " data file";
    VectorSeries s;
    int line_no = 0;
    auto bad = [&](const std::string& why) { throw InputError(path.string(), line_no, element, why); };
    for (std::string line; std::getline(in, line);) {
        ++line_no;
        const std::vector<std::string> row = split_data_row(line);
        if (skipped_data_row(row)) continue;
        if (row.size() < 4) bad("a row of " + std::to_string(row.size()) + " values, expected \"time x y z\"");
        double v[4];
        for (int c = 0; c < 4; ++c) {
            if (c > 0 && is_none(row[std::size_t(c)])) {
                v[c] = kNone;
                continue;
            }
            char* end = nullptr;
            v[c] = std::strtod(row[std::size_t(c)].c_str(), &end);
            if (end != row[std::size_t(c)].c_str() + row[std::size_t(c)].size() || !std::isfinite(v[c]) ||
                std::fabs(v[c]) > kMaxMagnitude)
                bad("column " + std::to_string(c) + " is '" + shown(row[std::size_t(c)], 40) +
                    "', expected a finite number" + (c ? " or none" : "") + " (a header line must start with #)");
        }
        if (const std::string p = order_problem(s, v[0], row[0]); !p.empty()) bad(p);
        s.time.push_back(v[0]);
        s.value.emplace_back(v[1], v[2], v[3]);
    }
    // As DualSPHysics: a data file gives at least two rows.
    if (s.time.size() < 2) throw InputError(path.string(), line_no, element, "fewer than two rows of \"time x y z\"");
    return s;
}
}  // namespace

VectorSeries read_floating_series(const Ctx& ctx, const Elem* e, const char* row) {
    if (has_attr(e, "file")) {
        if (e->FirstChildElement(row)) fail(ctx, e, std::string("give file=\"...\" or <") + row + "> rows, not both");
        return read_file(ctx, e, attr_str(e, "file"));
    }
    VectorSeries s;
    for_children(ctx, e, {row}, [&](const Elem* r) {
        const double t = req_double(ctx, r, "time");
        if (const std::string p = order_problem(s, t, attr_str(r, "time")); !p.empty()) fail(ctx, r, p);
        Eigen::Vector3d v;
        const char* names[3] = {"x", "y", "z"};
        for (int c = 0; c < 3; ++c) {
            const std::string text = attr_str(r, names[c]);
            v[c] = text.empty() || is_none(text) ? kNone : attr_double(ctx, r, names[c], 0);
        }
        s.time.push_back(t);
        s.value.push_back(v);
    });
    if (s.empty()) fail(ctx, e, std::string("no <") + row + " time=\"..\" x=\"..\" y=\"..\" z=\"..\"/> rows and no file=\"...\"");
    return s;
}

}  // namespace surge::gencase
