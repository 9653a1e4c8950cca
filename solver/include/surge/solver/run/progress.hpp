// What a run prints: every line goes to the console and to out/run.log (RunLog), and
// a progress line (simulated time, steps, dt, ETA, particle-steps/s) at each output
// and every few wall seconds in between (Progress).
#pragma once

#include "surge/core/staging.hpp"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>

namespace surge::solver {

class RunLog {
public:
    // Appends to path (a restart adds to the log of the run it continues).
    // console and errors: where lines and errors are shown (std::cout / std::cerr).
    // Each line is shown first, then appended to the file whole (OutputError when the file
    // cannot take it: the console has the line all the same).
    RunLog(const std::filesystem::path& path, std::ostream* console, std::ostream* errors);
    void line(const std::string& text);      // console + file
    void file_only(const std::string& text); // settings and the like, not worth the screen
    void error(const std::string& text);     // console error stream + file
    void sync() { file_.sync(); }

private:
    AppendFile file_;
    std::ostream* console_;
    std::ostream* errors_;
};

std::string format_duration(double seconds);   // "1:02:03", "4:05", "12.3 s"

class Progress {
public:
    using Clock = std::chrono::steady_clock;
    // t0 and steps0: where this run started; tmax: where it ends.
    Progress(double t0, std::uint64_t steps0, double tmax, std::size_t particles,
             double interval_s);
    // True when interval_s of wall time has passed since the last line.
    bool due() const;
    std::string line(double t, std::uint64_t steps, double dt);   // and resets the timer
    double elapsed_s() const;

private:
    double t0_, tmax_;
    std::uint64_t steps0_;
    std::size_t particles_;
    double interval_s_;
    Clock::time_point start_, last_;
};

}  // namespace surge::solver
