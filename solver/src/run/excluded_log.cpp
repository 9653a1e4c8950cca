#include "surge/solver/run/excluded_log.hpp"

#include <cstdio>
#include <string>

namespace surge::solver {
namespace fs = std::filesystem;

const char* ExcludedLog::header() {
    return "time [s],id,x [m],y [m],z [m],vx [m/s],vy [m/s],vz [m/s],rho [kg/m^3],reason\n";
}

ExcludedLog::ExcludedLog(const fs::path& path, long long keep_bytes) : file_(path, keep_bytes) {
    if (keep_bytes < 0) file_.append(header());
}

void ExcludedLog::append(const std::vector<ExcludedParticle>& rows) {
    if (rows.empty()) return;
    std::string text;
    char buf[512];
    for (const ExcludedParticle& e : rows) {
        // %.17g round-trips doubles, %.9g floats: the file is exact and deterministic.
        std::snprintf(buf, sizeof buf, "%.17g,%u,%.17g,%.17g,%.17g,%.9g,%.9g,%.9g,%.9g,%s\n", e.time,
                      static_cast<unsigned>(e.id), e.position.x(), e.position.y(), e.position.z(),
                      e.velocity.x(), e.velocity.y(), e.velocity.z(), static_cast<double>(e.rho),
                      to_string(e.reason));
        text += buf;
    }
    file_.append(text);   // all rows of the step or none
    rows_ += rows.size();
}

}  // namespace surge::solver
