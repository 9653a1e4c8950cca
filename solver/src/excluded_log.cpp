#include "surge/solver/excluded_log.hpp"

#include "surge/core/errors.hpp"

#include <cerrno>
#include <cstring>
#include <string>

namespace surge::solver {
namespace fs = std::filesystem;

const char* ExcludedLog::header() {
    return "time [s],id,x [m],y [m],z [m],vx [m/s],vy [m/s],vz [m/s],rho [kg/m^3],reason\n";
}

ExcludedLog::ExcludedLog(const fs::path& path, long long keep_bytes) : path_(path) {
    if (keep_bytes >= 0) {
        std::error_code ec;
        if (!fs::exists(path_))
            throw RunError(path_.string() + ": missing (the checkpoint expects it to exist)");
        if (static_cast<long long>(fs::file_size(path_)) < keep_bytes)
            throw RunError(path_.string() + ": shorter than the checkpoint recorded (" +
                           std::to_string(keep_bytes) + " bytes); it was changed after the run");
        fs::resize_file(path_, static_cast<std::uintmax_t>(keep_bytes), ec);
        if (ec) throw RunError(path_.string() + ": cannot truncate: " + ec.message());
        f_ = std::fopen(path_.c_str(), "ab");
        bytes_ = keep_bytes;
    } else {
        f_ = std::fopen(path_.c_str(), "wb");
    }
    if (!f_) throw RunError(path_.string() + ": cannot open for writing: " + std::strerror(errno));
    if (keep_bytes < 0) {
        std::fputs(header(), f_);
        std::fflush(f_);
        bytes_ = static_cast<long long>(std::strlen(header()));
    }
}

ExcludedLog::~ExcludedLog() {
    if (f_) std::fclose(f_);
}

void ExcludedLog::append(const std::vector<ExcludedParticle>& rows) {
    if (rows.empty()) return;
    for (const ExcludedParticle& e : rows) {
        // %.17g round-trips doubles, %.9g floats: the file is exact and deterministic.
        int n = std::fprintf(f_, "%.17g,%u,%.17g,%.17g,%.17g,%.9g,%.9g,%.9g,%.9g,%s\n", e.time,
                             static_cast<unsigned>(e.id), e.position.x(), e.position.y(),
                             e.position.z(), e.velocity.x(), e.velocity.y(), e.velocity.z(),
                             static_cast<double>(e.rho), to_string(e.reason));
        if (n < 0) throw RunError(path_.string() + ": cannot write");
        bytes_ += n;
        ++rows_;
    }
    if (std::fflush(f_) != 0) throw RunError(path_.string() + ": cannot write");
}

}  // namespace surge::solver
