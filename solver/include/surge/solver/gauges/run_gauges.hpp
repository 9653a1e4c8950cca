// In-run gauges (execution/special/gauges): sampled by the run loop every computedt into
// CASEDIR/out/gauges/NAME.csv, with the same gauge_math routines as `surge post gauges`.
//
//  - swl: free-surface elevation on the vertical segment point0 -> point2 (at point0's x, y),
//    sampled every pointdp: MeasureTool's highest z where the fluid kernel sum reaches
//    0.4 (2-D) or 0.5 (3-D). Columns: time [s], z_surface [m].
//  - velocity: Shepard-interpolated fluid velocity at `point`.
//    Columns: time [s], vx [m/s], vy [m/s], vz [m/s].
// An empty cell means the gauge saw no water (never a number). A gauge samples at the first
// step whose time reaches k * computedt (computedt 0: TimeOut), within [start, end]
// (end < 0: to the end of the run). Rows are flushed as written, so a checkpoint never
// refers to rows that are not on disk; on --restart each file is cut back to the rows at or
// before the checkpoint time and continued, which makes it identical to an uninterrupted
// run's.
#pragma once

#include "surge/core/case_model.hpp"
#include "surge/solver/simulation.hpp"

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace surge::solver {

// One gauge's value at a snapshot (fluid particles only are used); empty entries: no water.
std::vector<std::optional<double>> measure_gauge(const Gauge& g, const CaseModel& model,
                                                 const Snapshot& s);

class GaugeRecorder {
public:
    // Checks every gauge (inside the case domain, pointdp > 0, unique names, a segment
    // that goes up) and throws RunError naming the gauge otherwise. Fresh run
    // (restart_time empty): creates `dir` and the files with their headers. Restart: cuts
    // each file back to the rows with time <= *restart_time.
    GaugeRecorder(const CaseModel& model, const std::filesystem::path& dir, double tout,
                  std::optional<double> restart_time);
    ~GaugeRecorder();
    bool empty() const { return gauges_.empty(); }
    // True when some gauge is due at simulated time t.
    bool due(double t) const;
    // Samples every gauge due at s.time and appends its row.
    void sample(const Snapshot& s);

private:
    struct Active {
        Gauge gauge;
        double dt = 0;
        long long next_k = 0;
        std::filesystem::path file;
        std::unique_ptr<std::ofstream> out;
        bool due(double t) const;
    };
    const CaseModel& model_;
    std::vector<Active> gauges_;
};

}  // namespace surge::solver
