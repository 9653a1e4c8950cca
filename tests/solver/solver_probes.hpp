// Measurements on solver snapshots shared by the solver and validation tests.
#pragma once

#include "surge/solver/sph/kernels.hpp"
#include "surge/solver/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace surge::test {

// Shepard-normalised SPH interpolation of the fluid pressure at (x, z) (2-D, x-z plane):
// p(r) = Σ_b p_b W_ab V_b / Σ_b W_ab V_b over fluid particles, V_b = m/ρ_b.
inline double probe_pressure_2d(const solver::Snapshot& s, double h, double x, double z) {
    solver::WendlandKernel<2> k(h);
    double num = 0, den = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s.type[i] != ParticleType::Fluid) continue;
        const double dx = s.pos[3 * i] - x, dz = s.pos[3 * i + 2] - z;
        const double r = std::sqrt(dx * dx + dz * dz);
        if (r >= 2 * h) continue;
        const double w = k.w(float(r)) / s.rho[i];
        num += s.press[i] * w;
        den += w;
    }
    return den > 0 ? num / den : 0;
}

inline double max_fluid_speed(const solver::Snapshot& s) {
    double vmax = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s.type[i] != ParticleType::Fluid) continue;
        double v2 = 0;
        for (int k = 0; k < 3; ++k) v2 += double(s.vel[3 * i + k]) * s.vel[3 * i + k];
        vmax = std::max(vmax, std::sqrt(v2));
    }
    return vmax;
}

// Highest fluid particle centre with x in [x0, x1].
inline double top_fluid_z(const solver::Snapshot& s, double x0, double x1) {
    double zmax = -1e30;
    for (std::size_t i = 0; i < s.size(); ++i)
        if (s.type[i] == ParticleType::Fluid && s.pos[3 * i] >= x0 && s.pos[3 * i] <= x1)
            zmax = std::max(zmax, s.pos[3 * i + 2]);
    return zmax;
}

// Dam-break front: the third-furthest fluid particle (in x) within 3 dp of the floor z = 0.
inline double dam_front_x(const solver::Snapshot& s, double dp) {
    std::vector<double> xs;
    for (std::size_t i = 0; i < s.size(); ++i)
        if (s.type[i] == ParticleType::Fluid && s.pos[3 * i + 2] <= 3 * dp) xs.push_back(s.pos[3 * i]);
    if (xs.size() < 3) return 0;
    std::nth_element(xs.begin(), xs.begin() + 2, xs.end(), std::greater<double>());
    return xs[2];
}

// Fluid mass: every fluid particle weighs m (massfluid), so the mass is exact iff the
// count is.
inline std::size_t fluid_count(const solver::Snapshot& s) {
    std::size_t n = 0;
    for (auto t : s.type) n += t == ParticleType::Fluid;
    return n;
}
inline double fluid_mass(const solver::Snapshot& s, double m) { return double(fluid_count(s)) * m; }

}  // namespace surge::test

#include "test_cases.hpp"

namespace surge::test {

// Still water W x W (2-D) run for T seconds; what acceptance 1 of issue 3 measures.
struct StillTankResult {
    double p_err[3] = {0, 0, 0};   // p/(rho0 g d) - 1 at depth d = 0.25, 0.5, 0.75 W (x = W/2)
    double surface_shift = 0;       // (highest fluid centre in the middle half) - (H - dp/2)
    double vmax_ratio = 0;          // max |v| / sqrt(g H) at T
    std::uint64_t excluded = 0, steps = 0;
    std::size_t fluid_initial = 0, fluid_final = 0;
    double mass_initial = 0, mass_final = 0;   // fluid mass [kg/m]
};

// Particle shifting of a run (Shifting, ShiftTFS; ShiftCoef stays at its default −2).
struct ShiftSetting {
    int mode = 0;
    double tfs = 0;
};
inline void apply(const ShiftSetting& s, CaseModel& m) {
    m.parameters.shifting = s.mode;
    m.parameters.shift_tfs = s.tfs;
}

// A change of the case's scheme parameters made before the run (nullptr: none).
using SchemeChange = void (*)(CaseModel&);

// `visco`: artificial viscosity alpha (the tank's only free numerical parameter here).
inline StillTankResult run_still_tank(double width, double dp, int boundary, double t_end,
                                      double visco = 0.01, ShiftSetting shift = {},
                                      SchemeChange scheme = nullptr) {
    CaseModel m = still_tank_2d(width, width, dp, boundary);
    m.parameters.visco = visco;
    apply(shift, m);
    if (scheme) scheme(m);
    auto sim = solver::Simulation::create(m);
    StillTankResult r;
    r.fluid_initial = fluid_count(sim->snapshot());
    r.mass_initial = fluid_mass(sim->snapshot(), m.constants.massfluid);
    while (sim->time() < t_end) sim->advance();
    const solver::Snapshot s = sim->snapshot();
    const double g = m.constants.gravity.norm(), rho0 = m.constants.rhop0, h = m.constants.h;
    r.fluid_final = fluid_count(s);
    r.mass_final = fluid_mass(s, m.constants.massfluid);
    const double f[3] = {0.25, 0.5, 0.75};
    for (int i = 0; i < 3; ++i) {
        const double d = f[i] * width;
        r.p_err[i] = probe_pressure_2d(s, h, width / 2, width - d) / (rho0 * g * d) - 1;
    }
    r.surface_shift = top_fluid_z(s, width / 4, 3 * width / 4) - (width - dp / 2);
    r.vmax_ratio = max_fluid_speed(s) / std::sqrt(g * width);
    r.excluded = sim->counters().excluded;
    r.steps = sim->counters().steps;
    return r;
}

// Dam break: front Z/L at T = t sqrt(2g/L) = 0.5, 1.0, ..., 3.0 (acceptance 2 of issue 3),
// the fluid mass at the end, and the number of fluid particles found beyond a wall.
struct DamBreakResult {
    double front[6] = {0, 0, 0, 0, 0, 0};
    double front_ko[7] = {0, 0, 0, 0, 0, 0, 0};   // at the times of Koshizuka & Oka
    double mass_initial = 0, mass_final = 0;
    std::size_t through_wall = 0;
    std::uint64_t excluded = 0;
};

inline const double kDamDualSph[6] = {1.13, 1.52, 2.00, 2.58, 3.29, 4.03};
// Koshizuka & Oka (1996), (T, Z/L): compared at their own times.
inline const double kKoT[7] = {0.381, 0.769, 1.153, 1.537, 1.935, 2.323, 2.719};
inline const double kKoZ[7] = {1.111, 1.252, 1.505, 1.892, 2.241, 2.615, 3.003};

inline DamBreakResult run_dam_break(double column, double tank_length, double tank_height,
                                    double dp, ShiftSetting shift = {},
                                    SchemeChange scheme = nullptr) {
    CaseModel m = dam_break_2d(column, tank_length, tank_height, dp);
    apply(shift, m);
    if (scheme) scheme(m);
    auto sim = solver::Simulation::create(m);
    const double g = m.constants.gravity.norm(), tref = std::sqrt(column / (2 * g));
    DamBreakResult r;
    const double mf = m.constants.massfluid;
    r.mass_initial = fluid_mass(sim->snapshot(), mf);
    // Sample times: T = 0.5 .. 3.0 and the 7 of Koshizuka & Oka, in increasing order.
    int id = 0, ik = 0;
    while (id < 6 || ik < 7) {
        const bool take_d = ik >= 7 || (id < 6 && 0.5 * (id + 1) <= kKoT[ik]);
        const double T = take_d ? 0.5 * (id + 1) : kKoT[ik];
        while (sim->time() < T * tref) sim->advance();
        const solver::Snapshot s = sim->snapshot();
        const double z = dam_front_x(s, dp) / column;
        (take_d ? r.front[id++] : r.front_ko[ik++]) = z;
        for (std::size_t k = 0; k < s.size(); ++k)
            if (s.type[k] == ParticleType::Fluid &&
                (s.pos[3 * k] < 0 || s.pos[3 * k] > tank_length || s.pos[3 * k + 2] < 0))
                ++r.through_wall;
    }
    r.mass_final = fluid_mass(sim->snapshot(), mf);
    r.excluded = sim->counters().excluded;
    return r;
}

}  // namespace surge::test
