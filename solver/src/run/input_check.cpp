#include "surge/solver/run/input_check.hpp"

#include "surge/core/errors.hpp"
#include "surge/solver/gauges/gauge_math.hpp"

#include <cmath>
#include <cstdio>

namespace surge::solver {

namespace {
std::string fmt3(double x, double y, double z) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", x, y, z);
    return buf;
}

// The solver uses the case's domain only when it has an extent on every axis it
// simulates (wcsph_setup.cpp); otherwise it takes the particles' own bounds.
bool has_domain(const CaseModel& m) {
    for (int a = 0; a < 3; ++a) {
        if (m.dim == 2 && a == 1) continue;
        if (!(m.domain.max[a] > m.domain.min[a])) return false;
    }
    return true;
}

// What is wrong with particle i, empty when nothing.
std::string problem(const CaseModel& m, const ParticleArrays& p, std::size_t i, bool domain) {
    const Vec3 r = p.position(i), v = p.velocity(i);
    if (!r.allFinite()) return "position " + fmt3(r.x(), r.y(), r.z()) + " is not finite";
    if (!v.allFinite()) return "velocity " + fmt3(v.x(), v.y(), v.z()) + " is not finite";
    char buf[96];
    if (!(std::isfinite(p.rho[i]) && p.rho[i] > 0)) {
        std::snprintf(buf, sizeof buf, "density %.9g is not a positive finite number", double(p.rho[i]));
        return buf;
    }
    if (!(std::isfinite(p.mass[i]) && p.mass[i] > 0)) {
        std::snprintf(buf, sizeof buf, "mass %.9g is not a positive finite number", double(p.mass[i]));
        return buf;
    }
    if (domain) {
        const std::string out = outside_domain(m, r);
        if (!out.empty()) return "position " + out;
    }
    return {};
}
}  // namespace

void check_initial_particles(const CaseModel& m, const std::string& file) {
    const ParticleArrays& p = m.particles;
    const bool domain = has_domain(m);
    std::size_t bad = 0, first = 0;
    std::string what;
    for (std::size_t i = 0; i < p.size(); ++i) {
        std::string w = problem(m, p, i, domain);
        if (w.empty()) continue;
        if (bad++ == 0) {
            first = i;
            what = std::move(w);
        }
    }
    if (bad == 0) return;
    throw RunError(file + ": particle id " + std::to_string(p.id[first]) + " (" +
                   to_string(p.type[first]) + ", mk " + std::to_string(p.mk[first]) + "): " + what +
                   (bad > 1 ? " (and " + std::to_string(bad - 1) + " more particles)" : "") +
                   "; nothing was run (regenerate the case with `surge gencase`)");
}

}  // namespace surge::solver
