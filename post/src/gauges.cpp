#include "surge/post/gauges.hpp"

#include "surge/core/errors.hpp"
#include "surge/solver/gauges/gauge_math.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace surge::post {
namespace {

solver::GaugeKernel kernel_of(const CaseModel& c) {
    return solver::GaugeKernel{c.parameters.kernel, c.dim, c.constants.h};
}

solver::FluidCloud cloud_of(const FluidOnly& f, const CaseModel& c) {
    solver::FluidCloud cl;
    cl.pos = f.pos.data();
    cl.rho = f.rho.data();
    cl.count = f.rho.size();
    cl.mass = c.constants.massfluid;
    return cl;
}

void check_inside(const CaseModel& c, double x, double y, double z, bool check_z,
                  const std::string& what) {
    const std::string out = solver::outside_domain(c, Vec3(x, y, z), check_z);
    if (!out.empty()) throw InputError("gauge", 0, "", what + " at " + out);
}

std::string fmt(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

// A column of `height` sampled every dz: at most kMaxColumnSamples samples (a dz of 1e-9 m
// would take hours per part file and resolve nothing: the kernel sum is smooth over dp).
void check_sampling_step(double height, double dz, const char* option) {
    if (!(dz > 0) || !std::isfinite(dz))
        throw InputError(option, 0, "", "must be a positive finite number (got " + fmt(dz) + ")");
    if (height / dz > solver::kMaxColumnSamples)
        throw InputError(option, 0, "", fmt(dz) + " m samples the " + fmt(height) +
                                            " m high domain " + fmt(height / dz) +
                                            " times per gauge and part (at most " +
                                            fmt(solver::kMaxColumnSamples) + "): use at least " +
                                            fmt(height / solver::kMaxColumnSamples) + " m");
}
}  // namespace

Series elevation_series(const RunFolder& run, const ElevationRequest& req) {
    const CaseModel& c = run.config();
    if (req.xs.empty()) throw InputError("gauge", 0, "", "no gauge position given (--x)");
    for (double x : req.xs) check_inside(c, x, req.y, 0, false, "gauge x = " + fmt(x));
    const double dz = req.dz > 0 ? req.dz : c.dp / 4;
    check_sampling_step(c.domain.max.z() - c.domain.min.z(), dz, "--dz");
    Series s;
    for (double x : req.xs)
        s.columns.push_back(c.dim == 2 ? "z_surface@x=" + fmt(x) + " [m]"
                                       : "z_surface@x=" + fmt(x) + ",y=" + fmt(req.y) + " [m]");
    const solver::GaugeKernel k = kernel_of(c);
    for (std::size_t p = 0; p < run.part_files().size(); ++p) {
        const Part part = run.read(p);
        const FluidOnly f = fluid_of(part);
        const solver::FluidCloud cl = cloud_of(f, c);
        std::vector<std::optional<double>> row;
        for (double x : req.xs) {
            const auto near = solver::near_vertical_line(cl, k, x, req.y);
            row.push_back(solver::free_surface_elevation(cl, near, k, x, req.y, c.domain.min.z(),
                                                         c.domain.max.z(), dz));
        }
        s.times.push_back(part.time);
        s.rows.push_back(std::move(row));
    }
    return s;
}

Series probe_series(const RunFolder& run, const std::vector<ProbePoint>& points,
                    const std::vector<std::string>& vars) {
    const CaseModel& c = run.config();
    if (points.empty()) throw InputError("points", 0, "", "no probe points given");
    for (const auto& pt : points) check_inside(c, pt.x, pt.y, pt.z, true, "probe point");
    Series s;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const std::string at = "@p" + std::to_string(i + 1);
        for (const auto& v : vars) {
            if (v == "vel") {
                for (const char* comp : {"vx", "vy", "vz"}) s.columns.push_back(comp + at + " [m/s]");
            } else if (v == "press") {
                s.columns.push_back("press" + at + " [Pa]");
            } else if (v == "rho") {
                s.columns.push_back("rho" + at + " [kg/m^3]");
            } else {
                throw InputError("--vars", 0, "", "unknown variable '" + v +
                                                      "' (expected vel, press or rho)");
            }
        }
    }
    const solver::GaugeKernel k = kernel_of(c);
    for (std::size_t p = 0; p < run.part_files().size(); ++p) {
        const Part part = run.read(p);
        const FluidOnly f = fluid_of(part);
        const solver::FluidCloud cl = cloud_of(f, c);
        std::vector<std::optional<double>> row;
        for (const auto& pt : points) {
            for (const auto& v : vars) {
                const float* field = v == "vel" ? f.vel.data() : v == "press" ? f.press.data() : f.rho.data();
                const int nc = v == "vel" ? 3 : 1;
                auto val = solver::shepard_interpolate(cl, field, nc, k, pt.x, pt.y, pt.z);
                for (int q = 0; q < nc; ++q)
                    row.push_back(val ? std::optional<double>((*val)[q]) : std::nullopt);
            }
        }
        s.times.push_back(part.time);
        s.rows.push_back(std::move(row));
    }
    return s;
}

std::vector<ProbePoint> read_points_file(const std::string& file) {
    std::ifstream in(file);
    if (!in) throw InputError(file, 0, "", "cannot open points file");
    std::vector<ProbePoint> pts;
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (auto h = line.find('#'); h != std::string::npos) line.erase(h);
        for (char& ch : line)
            if (ch == ',' || ch == ';' || ch == '\t') ch = ' ';
        std::istringstream ss(line);
        ProbePoint p;
        if (!(ss >> p.x)) continue;  // blank line
        std::string rest;
        if (!(ss >> p.y >> p.z) || (ss >> rest))
            throw InputError(file, n, "", "expected three numbers \"x y z\" per line");
        pts.push_back(p);
    }
    if (pts.empty()) throw InputError(file, 0, "", "no points in the file");
    return pts;
}

void write_csv(std::ostream& out, const Series& s) {
    out << "time [s]";
    for (const auto& c : s.columns) out << "," << c;
    out << "\n";
    char buf[64];
    for (std::size_t r = 0; r < s.times.size(); ++r) {
        std::snprintf(buf, sizeof buf, "%.9g", s.times[r]);
        out << buf;
        for (const auto& v : s.rows[r]) {
            out << ",";
            if (v) {
                std::snprintf(buf, sizeof buf, "%.9g", *v);
                out << buf;
            }
        }
        out << "\n";
    }
}

}  // namespace surge::post
