// Reading any numeric CSV with a header line (gauge records, experiment files, floating.csv):
// the columns by name, empty cells kept as "no value" (a gauge that saw no water).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace surge::post {

struct CsvTable {
    std::filesystem::path file;
    std::vector<std::string> header;                     // column names as written
    std::vector<std::vector<std::optional<double>>> rows;
    std::vector<int> lines;                              // file line of each row (1-based)

    // Index of a column by its exact name, or by the name without a trailing " [unit]"
    // (or "[unit]").
    // Throws InputError naming the file and listing the columns when absent.
    std::size_t column(const std::string& name) const;
};

// Throws InputError (FILE:LINE) on a missing file, no header, a row with a different
// number of cells or a cell that is not a number. Lines starting with '#' and blank lines
// are skipped. Comma separated; surrounding spaces and quotes around names are removed.
CsvTable read_csv_table(const std::filesystem::path& file);

}  // namespace surge::post
