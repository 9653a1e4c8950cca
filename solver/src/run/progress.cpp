#include "surge/solver/run/progress.hpp"

#include "surge/core/errors.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

namespace surge::solver {

RunLog::RunLog(const std::filesystem::path& path, std::ostream* console, std::ostream* errors)
    : file_(AppendFile::open_existing(path)), console_(console), errors_(errors) {}

void RunLog::line(const std::string& text) {
    if (console_) *console_ << text << std::endl;
    file_.append(text + "\n");
}

void RunLog::file_only(const std::string& text) { file_.append(text + "\n"); }

void RunLog::error(const std::string& text) {
    if (errors_) *errors_ << text << std::endl;
    file_.append(text + "\n");
}

std::string format_duration(double s) {
    if (!std::isfinite(s) || s < 0) return "?";
    char buf[64];
    if (s < 60) {
        std::snprintf(buf, sizeof buf, "%.1f s", s);
    } else {
        const long long t = std::llround(s);
        if (t >= 3600)
            std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", t / 3600, (t / 60) % 60, t % 60);
        else
            std::snprintf(buf, sizeof buf, "%lld:%02lld", t / 60, t % 60);
    }
    return buf;
}

Progress::Progress(double t0, std::uint64_t steps0, double tmax, std::size_t particles,
                   double interval_s)
    : t0_(t0), tmax_(tmax), steps0_(steps0), particles_(particles), interval_s_(interval_s),
      start_(Clock::now()), last_(start_) {}

bool Progress::due() const {
    return std::chrono::duration<double>(Clock::now() - last_).count() >= interval_s_;
}

double Progress::elapsed_s() const {
    return std::chrono::duration<double>(Clock::now() - start_).count();
}

std::string Progress::line(double t, std::uint64_t steps, double dt) {
    last_ = Clock::now();
    const double wall = elapsed_s();
    const double done = t - t0_;
    // ETA from the mean rate of this run: simple, and steady once dt has settled.
    const double eta = t >= tmax_ ? 0.0 : done > 0 ? wall * (tmax_ - t) / done : -1;
    const double psps =
        wall > 0 ? static_cast<double>(particles_) * static_cast<double>(steps - steps0_) / wall
                 : 0;
    const double pct = tmax_ > 0 ? 100.0 * t / tmax_ : 100.0;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "t = %.6f s / %.6g (%5.1f %%)  step %llu  dt %.3e s  ETA %s  %.3g particle-steps/s",
                  t, tmax_, pct, static_cast<unsigned long long>(steps), dt,
                  format_duration(eta).c_str(), psps);
    return buf;
}

}  // namespace surge::solver
