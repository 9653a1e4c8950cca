// out/run_summary.json: what a run did and how fast, measured the way the field does
// (particle-steps per second = N * steps / wall seconds; pair interactions per second).
#pragma once

#include "surge/core/clock.hpp"
#include "surge/solver/simulation.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

namespace surge::solver {

struct RunSummary {
    std::string case_name;
    std::string status = "running";   // finished | interrupted | failed
    std::string message;              // why it stopped, one line
    bool restarted = false;
    int threads = 1;
    std::size_t particles = 0;        // at the start of this run
    std::size_t particles_final = 0;
    std::size_t fluid_final = 0;
    std::uint64_t steps = 0;          // total, since t = 0
    std::uint64_t steps_this_run = 0;
    double time_start = 0;            // simulated time this run started from
    double simulated_seconds = 0;     // simulated time reached
    double wall_seconds = 0;          // this run (process), excluding case reading
    double wall_seconds_total = 0;    // including the runs this one restarted from
    double particle_steps_per_second = 0;
    double pair_interactions_per_second = 0;
    std::uint64_t pair_interactions_this_run = 0;
    std::uint64_t dtmin_steps = 0;
    std::uint64_t excluded = 0;
    int parts_written = 0;            // this run
    std::size_t peak_memory_bytes = 0;        // peak resident set (getrusage)
    std::size_t solver_memory_bytes = 0;      // Simulation::memory_bytes()
    double memory_per_particle_bytes = 0;     // solver memory / particles
    double peak_memory_per_particle_bytes = 0;
    PhaseTimes phases;                        // wall seconds per phase, this run
    std::string started_utc, finished_utc;

    // Fills the derived rates from the raw numbers.
    void derive();
    std::string to_json() const;
    void write(const std::filesystem::path& path) const;   // atomic
};

std::size_t peak_rss_bytes();   // getrusage(RUSAGE_SELF).ru_maxrss
using surge::utc_now;           // core/clock.hpp

}  // namespace surge::solver
