#include "surge/solver/gauges/run_gauges.hpp"

#include "surge/core/errors.hpp"
#include "surge/solver/gauges/gauge_math.hpp"

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

namespace surge::solver {
namespace fs = std::filesystem;

namespace {

std::string fmt(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

std::string where(const Gauge& g) { return "execution/special/gauges " + g.kind + " '" + g.name + "'"; }

// Genuinely malformed gauges stop the run before the first step. A line or point outside
// the domain (or in a wall) is not malformed: DualSPHysics runs it, the part outside sees
// no water, and a gauge wholly outside gets one warning line (returned, for the run log).
std::optional<std::string> check_gauge(const Gauge& g, const CaseModel& m) {
    std::optional<std::string> warning;
    if (g.kind == "swl") {
        if (!(g.pointdp > 0)) throw RunError(where(g) + ": pointdp must be positive");
        const double length = (g.point2 - g.point0).norm();
        if (length / g.pointdp > kMaxColumnSamples)
            throw RunError(where(g) + ": pointdp " + fmt(g.pointdp) + " m samples the line more than " +
                           fmt(kMaxColumnSamples) + " times (use at least " +
                           fmt(length / kMaxColumnSamples) + " m)");
        if (g.masslimit < 0 || g.masslimit_coef < 0)
            throw RunError(where(g) + ": masslimit must be positive");
        if (!segment_meets_domain(m, g.point0, g.point2))
            warning = where(g) + ": point0 " + outside_domain(m, g.point0) +
                      ", and the whole line to point2 with it: it sees no water";
    } else if (g.kind == "velocity") {
        const std::string out = outside_domain(m, g.point0);
        if (!out.empty()) warning = where(g) + ": point " + out + ": it sees no water";
    } else if (g.kind == "maxz") {
        if (!(g.point2.z() > g.point0.z())) throw RunError(where(g) + ": height must be positive");
        if (!(g.distlimit > 0 || g.distlimit_coefh > 0)) throw RunError(where(g) + ": distlimit must be positive");
        if (!segment_meets_domain(m, g.point0, g.point2))
            warning = where(g) + ": its vertical from point0 misses the case domain: it sees no water";
    } else if (g.kind != "force") {
        throw RunError(where(g) + ": unknown gauge kind (expected swl, velocity, maxz or force)");
    }
    if (g.computedt < 0) throw RunError(where(g) + ": computedt must be >= 0");
    if (g.name.empty() || g.name.find_first_of("/\\") != std::string::npos)
        throw RunError(where(g) + ": the name must be non-empty and hold no '/' (it names the file)");
    return warning;
}

// Columns as DualSPHysics names them (swlx, swly, swlz), in Surge's `name [unit]` style.
std::string header_of(const Gauge& g, const CaseModel& m) {
    if (g.kind == "maxz") return "time [s],zmax [m]";
    if (g.kind == "force")
        return m.dim == 2 ? "time [s],fx [N/m],fy [N/m],fz [N/m]" : "time [s],fx [N],fy [N],fz [N]";
    return g.kind == "swl" ? "time [s],swlx [m],swly [m],swlz [m]"
                           : "time [s],vx [m/s],vy [m/s],vz [m/s]";
}

// A force gauge's target: the absolute mk of the fixed or moving particles of its mkbound.
int force_target(const Gauge& g, const CaseModel& m) {
    for (const MkInfo& i : m.mks)
        if (i.type != ParticleType::Fluid && i.mkvalue == g.mkbound) {
            if (i.type == ParticleType::Floating)
                throw RunError(where(g) + ": mkbound " + std::to_string(g.mkbound) +
                               " is a floating body (its fluid force is in out/floating.csv)");
            return i.mk;
        }
    throw RunError(where(g) + ": mkbound " + std::to_string(g.mkbound) + " has no particles");
}

// The kernel-sum threshold of an swl gauge: masslimit / massfluid (the measured mass is
// massfluid x S), masslimit = coef x massfluid or the given kg.
double swl_threshold(const Gauge& g, const CaseModel& m) {
    if (g.masslimit > 0) return g.masslimit / m.constants.massfluid;
    if (g.masslimit_coef > 0) return g.masslimit_coef;
    return surface_threshold(m.dim);
}

}  // namespace

std::vector<double> measure_gauge(const Gauge& g, const CaseModel& model, const Snapshot& s) {
    if (g.kind == "force") throw RunError(where(g) + ": a force gauge is measured by the solver, not from a snapshot");
    std::vector<double> pos;
    std::vector<float> rho, vel;
    pos.reserve(3 * s.size());
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s.type[i] != ParticleType::Fluid) continue;
        pos.insert(pos.end(), {s.pos[3 * i], s.pos[3 * i + 1], s.pos[3 * i + 2]});
        vel.insert(vel.end(), {s.vel[3 * i], s.vel[3 * i + 1], s.vel[3 * i + 2]});
        rho.push_back(s.rho[i]);
    }
    FluidCloud c;
    c.pos = pos.data();
    c.rho = rho.data();
    c.count = rho.size();
    c.mass = model.constants.massfluid;
    const GaugeKernel k{model.parameters.kernel, model.dim, model.constants.h};
    if (g.kind == "maxz") {
        const double r = g.distlimit_coefh > 0 ? g.distlimit_coefh * model.constants.h : g.distlimit;
        return {max_fluid_z(c, model.dim, g.point0, g.point2.z(), r)};
    }
    if (g.kind == "swl") {
        const Vec3 p = swl_point(c, near_segment(c, k, g.point0, g.point2), k, g.point0, g.point2,
                                 g.pointdp, swl_threshold(g, model));
        return {p.x(), p.y(), p.z()};
    }
    // No fluid within the support (outside the domain, in a wall, in the air): 0, the
    // value DualSPHysics' velocity gauge gives there (its sum over no particles).
    const auto v = shepard_interpolate(c, vel.data(), 3, k, g.point0.x(), g.point0.y(),
                                       g.point0.z());
    if (!v) return {0.0, 0.0, 0.0};
    return {(*v)[0], (*v)[1], (*v)[2]};
}

bool GaugeRecorder::Active::due(double t) const {
    const double eps = 1e-9 * dt;
    if (t + eps < gauge.start) return false;
    if (gauge.end >= 0 && t > gauge.end + eps) return false;
    return t + eps >= next_k * dt;
}

GaugeRecorder::GaugeRecorder(const CaseModel& model, const fs::path& dir, double tout,
                             const std::map<std::string, GaugeMark>* restart)
    : model_(model) {
    std::set<std::string> names;
    for (const Gauge& g : model.gauges) {
        if (auto w = check_gauge(g, model)) warnings_.push_back("warning: " + *w);
        if (!names.insert(g.name).second)
            throw RunError(where(g) + ": two gauges share this name (each names a file)");
    }
    if (model.gauges.empty()) return;
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw OutputError(dir.string() + ": cannot create folder: " + ec.message(), ec.value());
    for (const Gauge& g : model.gauges) {
        Active a;
        a.gauge = g;
        a.dt = g.computedt > 0 ? g.computedt : tout;
        if (g.kind == "force") a.mk = force_target(g, model);
        const fs::path file = dir / (g.name + ".csv");
        const auto mark = restart ? restart->find(g.name) : std::map<std::string, GaugeMark>::const_iterator{};
        if (restart && mark != restart->end()) {
            a.out = std::make_unique<AppendFile>(file, mark->second.bytes);
            a.next_k = mark->second.next_k;
        } else {
            if (restart)
                throw RunError(file.string() + ": the checkpoint has no record of gauge '" + g.name +
                               "'; run without --restart to start fresh");
            a.out = std::make_unique<AppendFile>(file, -1);
            a.out->append(header_of(g, model) + "\n");
        }
        gauges_.push_back(std::move(a));
    }
}

GaugeRecorder::~GaugeRecorder() = default;

bool GaugeRecorder::due(double t) const {
    for (const auto& a : gauges_)
        if (a.due(t)) return true;
    return false;
}

void GaugeRecorder::sample(const Snapshot& s, Simulation& sim) {
    for (auto& a : gauges_) {
        if (!a.due(s.time)) continue;
        std::string row = fmt(s.time);
        std::vector<double> values;
        if (a.gauge.kind == "force") {
            const Vec3 f = sim.fluid_force_on(a.mk);
            values = {f.x(), f.y(), f.z()};
        } else {
            values = measure_gauge(a.gauge, model_, s);
        }
        for (double v : values) row += "," + fmt(v);
        a.out->append(row + "\n");
        a.next_k = static_cast<long long>(std::floor((s.time + 1e-9 * a.dt) / a.dt)) + 1;
    }
}

std::map<std::string, GaugeMark> GaugeRecorder::marks() const {
    std::map<std::string, GaugeMark> m;
    for (const auto& a : gauges_) m[a.gauge.name] = GaugeMark{a.out->bytes(), a.next_k};
    return m;
}

void GaugeRecorder::sync() {
    for (auto& a : gauges_) a.out->sync();
}

}  // namespace surge::solver
