#include "surge/post/csv_table.hpp"

#include "surge/core/errors.hpp"

#include <cerrno>
#include <cstdlib>
#include <fstream>

namespace surge::post {
namespace {

std::string trim(std::string s) {
    const char* ws = " \t\r\"";
    const auto a = s.find_first_not_of(ws);
    if (a == std::string::npos) return "";
    const auto b = s.find_last_not_of(ws);
    return s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> cells;
    std::string cur;
    for (char ch : line) {
        if (ch == ',') {
            cells.push_back(trim(cur));
            cur.clear();
        } else {
            cur += ch;
        }
    }
    cells.push_back(trim(cur));
    return cells;
}

// "time [s]" -> "time"; also "time[s]", the style of floating.csv before the headers
// were made one style, so that older runs stay readable.
std::string without_unit(const std::string& name) {
    const auto k = name.rfind('[');
    if (k == std::string::npos || k == 0 || name.back() != ']') return name;
    return name.substr(0, name[k - 1] == ' ' ? k - 1 : k);
}

}  // namespace

std::size_t CsvTable::column(const std::string& name) const {
    for (std::size_t k = 0; k < header.size(); ++k)
        if (header[k] == name) return k;
    for (std::size_t k = 0; k < header.size(); ++k)
        if (without_unit(header[k]) == name) return k;
    std::string list;
    for (const auto& h : header) list += (list.empty() ? "'" : ", '") + h + "'";
    throw InputError(file.string(), 1, "column " + name, "no such column; the header has " + list);
}

CsvTable read_csv_table(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw InputError(file.string(), 0, "", "cannot open the file");
    CsvTable t;
    t.file = file;
    std::string line;
    int lineno = 0;
    while (std::getline(in, line)) {
        ++lineno;
        const std::string s = trim(line);
        if (s.empty() || s[0] == '#') continue;
        if (t.header.empty()) {
            t.header = split(s);
            continue;
        }
        auto cells = split(s);
        if (cells.size() != t.header.size())
            throw InputError(file.string(), lineno, "",
                             "expected " + std::to_string(t.header.size()) + " cells as in the header, found " +
                                 std::to_string(cells.size()));
        std::vector<std::optional<double>> row;
        row.reserve(cells.size());
        for (std::size_t k = 0; k < cells.size(); ++k) {
            if (cells[k].empty()) {
                row.emplace_back();
                continue;
            }
            char* end = nullptr;
            errno = 0;
            const double v = std::strtod(cells[k].c_str(), &end);
            if (end == cells[k].c_str() || *end != '\0' || errno == ERANGE)
                throw InputError(file.string(), lineno, "column " + t.header[k],
                                 "'" + cells[k] + "' is not a number");
            row.push_back(v);
        }
        t.rows.push_back(std::move(row));
        t.lines.push_back(lineno);
    }
    if (t.header.empty()) throw InputError(file.string(), 0, "", "empty file (expected a header line)");
    return t;
}

}  // namespace surge::post
