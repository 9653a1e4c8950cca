// `surge run` as a library call: read the case folder, advance the Simulation to tmax,
// write part files, the .pvd series, excluded.csv, run.log, run_summary.json and the
// checkpoint; stop cleanly on SIGINT/SIGTERM and on a blow-up. The loop knows nothing
// of the physics (it only sees the Simulation interface).
#pragma once

#include "surge/solver/run/run_summary.hpp"
#include "surge/solver/simulation.hpp"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>

namespace surge::solver {

struct RunOptions {
    std::filesystem::path casedir;
    int threads = 0;                  // 0: all cores (omp_get_num_procs)
    std::optional<double> tmax;       // overrides TimeMax of the case
    std::optional<double> tout;       // overrides TimeOut of the case
    bool restart = false;             // continue from out/checkpoint.h5
    bool vtk = true;                  // part_NNNN.vtu + parts.pvd
    double progress_interval_s = 5;   // wall seconds between progress lines
    std::ostream* console = nullptr;  // progress and errors; nullptr: std::cout and std::cerr
    // The solver to run; empty means Simulation::create (tests may put a double here).
    std::function<std::unique_ptr<Simulation>(const CaseModel&)> make_simulation;
    // Behaves as if SIGINT arrived during step `stop_after_steps` of this run (0: never).
    std::uint64_t stop_after_steps = 0;
};

enum class RunStatus { Finished, Interrupted, Failed };
const char* to_string(RunStatus s);

struct RunOutcome {
    RunStatus status = RunStatus::Failed;
    int exit_code = 1;      // core/exit_codes.hpp: 0 finished, 1 failed, 3 output failure, 128 + signal
    std::string message;    // one line, also in run.log and run_summary.json
    RunSummary summary;
};

inline constexpr const char* kOutDirName = "out";

// Problems found before the first step (no case, bad case, no checkpoint to restart
// from) throw RunError with a one-line message; what happens after is in RunOutcome.
RunOutcome run_case(const RunOptions& options);

// Moves an existing, non-empty CASEDIR/out aside to CASEDIR/out.old-N (smallest free N)
// and returns the new name; empty when there was nothing to move.
std::filesystem::path move_old_output_aside(const std::filesystem::path& out);

}  // namespace surge::solver
