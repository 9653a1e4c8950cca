#include "surge/post/energy.hpp"

#include "surge/core/case_file.hpp"
#include "surge/core/errors.hpp"
#include "surge/post/csv_table.hpp"

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>
#include <unordered_map>

namespace surge::post {
namespace fs = std::filesystem;

double tait_internal_energy(double rho, double rho0, double b, double gamma) {
    const double x = rho / rho0;
    return b / (rho0 * (gamma - 1.0)) * (std::pow(x, gamma - 1.0) - 1.0) + b * (1.0 / rho - 1.0 / rho0);
}

namespace {

// A floating body's state at one time, from out/floating.csv.
struct BodyState {
    double mass = 0;
    Eigen::Vector3d c, v, w;
    Eigen::Quaterniond q;
};

// Rows of out/floating.csv keyed by mk, in time order.
std::map<int, std::vector<std::pair<double, BodyState>>> read_bodies(const fs::path& csv) {
    const CsvTable t = read_csv_table(csv);
    const auto col = [&](const char* n) { return t.column(n); };
    const std::size_t it = col("time"), imk = col("mk"), im = col("mass");
    const std::size_t ic[3] = {col("cx"), col("cy"), col("cz")};
    const std::size_t iv[3] = {col("vx"), col("vy"), col("vz")};
    const std::size_t iw[3] = {col("wx"), col("wy"), col("wz")};
    const std::size_t iq[4] = {col("qw"), col("qx"), col("qy"), col("qz")};
    std::map<int, std::vector<std::pair<double, BodyState>>> out;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const auto& row = t.rows[r];
        auto get = [&](std::size_t k) {
            if (!row[k])
                throw InputError(csv.string(), t.lines[r], "column " + t.header[k], "empty cell");
            return *row[k];
        };
        BodyState s;
        s.mass = get(im);
        for (int k = 0; k < 3; ++k) {
            s.c[k] = get(ic[k]);
            s.v[k] = get(iv[k]);
            s.w[k] = get(iw[k]);
        }
        s.q = Eigen::Quaterniond(get(iq[0]), get(iq[1]), get(iq[2]), get(iq[3])).normalized();
        out[static_cast<int>(get(imk))].emplace_back(get(it), s);
    }
    return out;
}

// The row at time t (written at the same step as the part file, so equal up to printing).
const BodyState* at_time(const std::vector<std::pair<double, BodyState>>& rows, double t) {
    const double tol = 1e-9 * std::max(1.0, std::fabs(t));
    for (const auto& [tr, s] : rows)
        if (std::fabs(tr - t) <= tol) return &s;
    return nullptr;
}

}  // namespace

std::vector<EnergyRow> energy_series(const RunFolder& run) {
    const fs::path& casedir = run.dir();
    const CaseModel model = read_case_file((casedir / kCaseFileName).string());
    const Constants& k = model.constants;
    std::unordered_map<std::uint32_t, float> mass;
    mass.reserve(model.particles.size());
    for (std::size_t i = 0; i < model.particles.size(); ++i)
        mass[model.particles.id[i]] = model.particles.mass[i];

    std::map<int, std::vector<std::pair<double, BodyState>>> bodies;
    std::map<int, Eigen::Matrix3d> inertia;
    if (!model.floatings.empty()) {
        const fs::path csv = casedir / "out" / "floating.csv";
        if (!fs::exists(csv))
            throw RunError(csv.string() + ": missing (the case has floating bodies; run `surge run` to make it)");
        bodies = read_bodies(csv);
        for (const auto& f : model.floatings)
            inertia[model.mkboundfirst + f.mkbound] = f.inertia;
    }

    std::vector<EnergyRow> rows;
    const Eigen::Vector3d g(k.gravity.x(), k.gravity.y(), k.gravity.z());
    for (std::size_t p = 0; p < run.part_files().size(); ++p) {
        const Part part = run.read(p);
        EnergyRow e;
        e.time = part.time;
        for (std::size_t i = 0; i < part.size(); ++i) {
            if (part.type[i] != ParticleType::Fluid) continue;
            const auto m = mass.find(part.id[i]);
            if (m == mass.end())
                throw RunError(part.file.string() + ": particle id " + std::to_string(part.id[i]) +
                               " is not in case.h5 (part file of another case?)");
            const double mi = m->second;
            const float* v = &part.vel[3 * i];
            const double* r = &part.pos[3 * i];
            e.fluid_kinetic += 0.5 * mi * (double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
            e.fluid_potential -= mi * (g[0] * r[0] + g[1] * r[1] + g[2] * r[2]);
            e.fluid_elastic += mi * tait_internal_energy(part.rho[i], k.rhop0, k.b, k.gamma);
        }
        for (const auto& [mk, states] : bodies) {
            const BodyState* s = at_time(states, part.time);
            if (!s) {
                char buf[64];
                std::snprintf(buf, sizeof buf, "%.9g", part.time);
                throw RunError((casedir / "out" / "floating.csv").string() + ": no row for body mk " +
                               std::to_string(mk) + " at t = " + buf + " s (" +
                               part.file.filename().string() + ")");
            }
            const Eigen::Matrix3d R = s->q.toRotationMatrix();
            const auto I = inertia.count(mk) ? inertia.at(mk) : Eigen::Matrix3d::Zero().eval();
            e.body_kinetic += 0.5 * s->mass * s->v.squaredNorm() + 0.5 * s->w.dot(R * I * R.transpose() * s->w);
            e.body_potential -= s->mass * g.dot(s->c);
        }
        rows.push_back(e);
    }
    return rows;
}

void write_energy_csv(std::ostream& os, const std::vector<EnergyRow>& rows, int dim) {
    const char* u = dim == 2 ? "[J/m]" : "[J]";
    os << "time [s],fluid_kinetic " << u << ",fluid_potential " << u << ",fluid_elastic " << u
       << ",body_kinetic " << u << ",body_potential " << u << ",total " << u << "\n";
    char buf[256];
    for (const auto& e : rows) {
        std::snprintf(buf, sizeof buf, "%.9g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n", e.time,
                      e.fluid_kinetic, e.fluid_potential, e.fluid_elastic, e.body_kinetic,
                      e.body_potential, e.total());
        os << buf;
    }
}

}  // namespace surge::post
