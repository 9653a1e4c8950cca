// What a run is about to write, printed before its first step: parts x bytes per part, and
// a warning when that is large (above kOutputWarnBytes) or more than the disk has free.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace surge::solver {

// Warn above this many bytes of part files (1 GiB).
constexpr double kOutputWarnBytes = 1024.0 * 1024.0 * 1024.0;

struct OutputEstimate {
    long long parts = 0;         // part files still to write
    double h5_bytes = 0;         // per part
    double vtu_bytes = 0;        // per part (0 with --no-vtk)
    double total() const { return static_cast<double>(parts) * (h5_bytes + vtu_bytes); }
};

// particles: now in the run; next_index: the next part's number (0 for a fresh run, which
// writes part_0000 at t = 0); parts are due at k*tout up to tmax.
OutputEstimate estimate_output(std::size_t particles, int next_index, double tmax, double tout, bool vtk);

// "output: 601 part files x 0.99 MB (h5 0.75 MB + vtu 0.24 MB) = 596 MB expected in DIR"
std::string describe_output(const OutputEstimate& e, const std::filesystem::path& dir);

// A warning line when the estimate is above kOutputWarnBytes or above free_bytes.
std::optional<std::string> output_warning(const OutputEstimate& e, std::uintmax_t free_bytes);

}  // namespace surge::solver
