// out/checkpoint.h5: everything needed to continue a run as if it had never stopped:
// the solver's state (Simulation::save_state under /sim) and the run loop's own
// (/runloop: next output index, the .pvd list, the length of excluded.csv, floating.csv and
// each gauge file, ...). Written whole or not at all with a checksum (core/h5.hpp), so the
// file on disk is always the last complete one.
#pragma once

#include "surge/solver/gauges/run_gauges.hpp"
#include "surge/solver/simulation.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace surge::solver {

inline constexpr const char* kCheckpointFormat = "surge-checkpoint";
inline constexpr int kCheckpointFormatVersion = 2;   // 2: lengths of floating.csv and the gauge files
inline constexpr const char* kCheckpointFileName = "checkpoint.h5";

struct LoopState {
    int next_out_index = 0;          // index of the next part file
    long long next_out_k = 0;        // the next output is due at next_out_k * tout
    double tout = 0;                 // output interval the run was started with
    long long excluded_bytes = -1;   // length of excluded.csv at the checkpoint
    long long floating_bytes = -1;   // length of floating.csv (-1: no floating bodies)
    std::map<std::string, GaugeMark> gauges;   // by gauge name: file length, next sample
    int last_part_index = -1;        // last part file written (-1: none yet)
    double last_part_time = 0;
    std::string case_config;         // config JSON of case.h5, to refuse a foreign checkpoint
    std::vector<std::pair<double, int>> pvd;   // (time, part index) of the .vtu files listed
    double wall_seconds_before = 0;  // wall time of the runs before this one
};

void write_checkpoint(const std::filesystem::path& path, const Simulation& sim,
                      const LoopState& loop);
// Restores sim and returns the loop state; RunError naming the file when it is missing,
// not a checkpoint, corrupt, or holds a non-finite number in the solver state (a NaN
// would abort the rigid-body library or run on silently).
LoopState read_checkpoint(const std::filesystem::path& path, Simulation& sim);

}  // namespace surge::solver
