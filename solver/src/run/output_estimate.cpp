// Expected output size of a run (output_estimate.hpp).
#include "surge/solver/run/output_estimate.hpp"

#include <cmath>
#include <cstdio>

namespace surge::solver {
namespace {

// part_NNNN.h5 is uncompressed: per particle id 4, pos 24, vel 12, rho 4, press 4, type 1 and
// mk 2 bytes (docs/file_formats.md), plus the file's metadata (measured: 10,240 bytes; the
// founding flume's 18,844 particles give 971,284 bytes).
constexpr double kH5BytesPerParticle = 51, kH5BytesPerFile = 10240;
// part_NNNN.vtu holds 73 bytes per particle before LZ4 (points 24, Vel 12, Rhop, Press, Idp,
// Type, Mk 4 each, one vertex cell 17). The founding flume's parts at 0.1, 0.2, 0.3 s took
// 49.2 to 49.4 bytes per particle (part_0000, all at rest, 25.6): 50 is used.
constexpr double kVtuBytesPerParticle = 50, kVtuBytesPerFile = 2048;

std::string megabytes(double bytes) {
    char buf[32];
    const double mb = bytes / 1e6;
    std::snprintf(buf, sizeof buf, mb >= 100 ? "%.0f MB" : mb >= 1 ? "%.3g MB" : "%.2g MB", mb);
    return buf;
}

}  // namespace

OutputEstimate estimate_output(std::size_t particles, int next_index, double tmax, double tout, bool vtk) {
    OutputEstimate e;
    const double n = static_cast<double>(particles);
    const long long last = tout > 0 ? static_cast<long long>(std::floor(tmax / tout * (1 + 1e-12) + 1e-12)) : 0;
    e.parts = std::max(0LL, last + 1 - next_index);
    e.h5_bytes = n * kH5BytesPerParticle + kH5BytesPerFile;
    e.vtu_bytes = vtk ? n * kVtuBytesPerParticle + kVtuBytesPerFile : 0;
    return e;
}

std::string describe_output(const OutputEstimate& e, const std::filesystem::path& dir) {
    std::string s = "output: " + std::to_string(e.parts) + " part files x " +
                    megabytes(e.h5_bytes + e.vtu_bytes);
    if (e.vtu_bytes > 0) s += " (h5 " + megabytes(e.h5_bytes) + " + vtu " + megabytes(e.vtu_bytes) + ")";
    return s + " = " + megabytes(e.total()) + " expected in " + dir.string();
}

std::optional<std::string> output_warning(const OutputEstimate& e, std::uintmax_t free_bytes) {
    const double total = e.total();
    const bool no_room = total > static_cast<double>(free_bytes);
    if (total <= kOutputWarnBytes && !no_room) return std::nullopt;
    std::string s = "the run will write about " + megabytes(total) + " of part files, " +
                    (no_room ? "more than the " + megabytes(static_cast<double>(free_bytes)) + " free on its disk"
                             : "more than " + megabytes(kOutputWarnBytes)) +
                    "; to write less: a longer TimeOut (--tout)";
    if (e.vtu_bytes > 0) s += ", --no-vtk (surge post vtk makes VTK files afterwards)";
    return s + ", or a shorter --tmax";
}

}  // namespace surge::solver
