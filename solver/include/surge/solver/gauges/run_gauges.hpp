// In-run gauges (execution/special/gauges): sampled by the run loop every computedt into
// CASEDIR/out/gauges/NAME.csv, with the same gauge_math routines as `surge post gauges`.
//
//  - swl: the water level on the line point0 -> point2 (any direction, sampled every
//    pointdp) as DualSPHysics 5.4 measures it: the first change from water to no water
//    walking from point0 (gauge_math.hpp swl_point). Columns: time [s], swlx [m],
//    swly [m], swlz [m], the position of that point; no water on the line: point0.
//  - velocity: Shepard-interpolated fluid velocity at `point`.
//    Columns: time [s], vx [m/s], vy [m/s], vz [m/s]; no fluid around the point: 0.
//  - maxz: the highest fluid particle near the vertical through point0. Columns: time [s],
//    zmax [m].
//  - force: the fluid's force on the fixed or moving particles of one mkbound (<target
//    mkbound>), as the solver's wall-force terms give it (Simulation::fluid_force_on).
//    Columns: time [s], fx, fy, fz in N (3-D) or N/m of width (2-D).
// Points outside the case domain or inside walls simply see no water, as in DualSPHysics:
// such gauges run (one wholly outside gets a warning line in the run log). A gauge samples at the first
// step whose time reaches k * computedt (computedt 0: TimeOut), within [start, end]
// (end < 0: to the end of the run). Rows are written whole (a failed write is cut back) and
// each file's length and next sample index go into the checkpoint; on --restart each file
// is cut back to exactly that length and continued from that index, which makes it
// identical to an uninterrupted run's (no row is judged by its printed time).
#pragma once

#include "surge/core/case_model.hpp"
#include "surge/core/staging.hpp"
#include "surge/solver/simulation.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace surge::solver {

// One gauge's values at a snapshot (fluid particles only are used): the columns after time.
// Not for force gauges, which need the solver (GaugeRecorder::sample).
std::vector<double> measure_gauge(const Gauge& g, const CaseModel& model, const Snapshot& s);

// Where a gauge's file stood at a checkpoint: its length and the index k of its next
// sample (due at k * computedt).
struct GaugeMark {
    long long bytes = -1;
    long long next_k = 0;
};

class GaugeRecorder {
public:
    // Checks every gauge (pointdp > 0, a known kind, unique names that can name a file)
    // and throws RunError naming the gauge otherwise; a gauge wholly outside the case
    // domain is kept, with a line in warnings(). Fresh run (restart
    // null): creates `dir` and the files with their headers. Restart: cuts each file back
    // to the length recorded for its gauge name and goes on from its next_k.
    GaugeRecorder(const CaseModel& model, const std::filesystem::path& dir, double tout,
                  const std::map<std::string, GaugeMark>* restart);
    ~GaugeRecorder();
    bool empty() const { return gauges_.empty(); }
    // One "warning: ..." line per gauge that lies wholly outside the case domain.
    const std::vector<std::string>& warnings() const { return warnings_; }
    // True when some gauge is due at simulated time t.
    bool due(double t) const;
    // Samples every gauge due at s.time (the state of `sim`) and appends its row.
    void sample(const Snapshot& s, Simulation& sim);
    // Each gauge's mark now (for the checkpoint), by gauge name.
    std::map<std::string, GaugeMark> marks() const;
    void sync();   // makes the rows durable (before a checkpoint)

private:
    struct Active {
        Gauge gauge;
        int mk = -1;   // force: the target's absolute mk
        double dt = 0;
        long long next_k = 0;
        std::unique_ptr<AppendFile> out;
        bool due(double t) const;
    };
    const CaseModel& model_;
    std::vector<Active> gauges_;
    std::vector<std::string> warnings_;
};

}  // namespace surge::solver
