// What the still-tank and dam-break runs of solver_probes.hpp must show, with the
// tolerances each test argues for itself; shared by the coarse tests
// (test_physics_coarse.cpp), the full-resolution ones (tests/validation) and the
// shifting checks (shifting_checks.hpp). Each prints its figures for the notes.
#pragma once

#include "solver_probes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace surge::test {

// Hydrostatic pressure at three depths, surface level and residual speed within the given
// tolerances, nothing excluded.
inline void expect_still(const StillTankResult& r, const char* label, double p_tol,
                         double surface_tol, double v_tol) {
    std::printf("still tank %s: p errors %+.4f %+.4f %+.4f, surface %+.5f m, "
                "vmax/sqrt(gH) %.4f, steps %llu\n",
                label, r.p_err[0], r.p_err[1], r.p_err[2], r.surface_shift, r.vmax_ratio,
                (unsigned long long)r.steps);
    for (double e : r.p_err) EXPECT_LT(std::fabs(e), p_tol);
    EXPECT_LT(std::fabs(r.surface_shift), surface_tol);
    EXPECT_LT(r.vmax_ratio, v_tol);
    EXPECT_EQ(r.excluded, 0u);
}

// The front Z/L at T = 0.5 … 3.0 within `tol` (relative) of DualSPHysics 5.4 at L/dp = 50.
inline void expect_front_near_dualsphysics(const DamBreakResult& r, const char* label, double tol) {
    for (int i = 0; i < 6; ++i) {
        const double T = 0.5 * (i + 1);
        std::printf("dam break %s: T=%.1f Z/L=%.3f DualSPHysics %.2f (%+.1f%%)\n", label, T,
                    r.front[i], kDamDualSph[i], 100 * (r.front[i] / kDamDualSph[i] - 1));
        EXPECT_NEAR(r.front[i] / kDamDualSph[i], 1.0, tol) << "T=" << T;
    }
}

// The front at the times of Koshizuka & Oka (1996) within `tol` (relative) of theirs.
inline void expect_front_near_koshizuka_oka(const DamBreakResult& r, const char* label, double tol) {
    for (int i = 0; i < 7; ++i) {
        std::printf("dam break %s: T=%.3f Z/L=%.3f Koshizuka & Oka %.3f (%+.1f%%)\n", label,
                    kKoT[i], r.front_ko[i], kKoZ[i], 100 * (r.front_ko[i] / kKoZ[i] - 1));
        EXPECT_NEAR(r.front_ko[i] / kKoZ[i], 1.0, tol) << "T=" << kKoT[i];
    }
}

// Fluid mass exact, nothing excluded, nothing through a wall.
inline void expect_dam_break_kept(const DamBreakResult& r) {
    EXPECT_EQ(r.mass_final, r.mass_initial);
    EXPECT_EQ(r.excluded, 0u);
    EXPECT_EQ(r.through_wall, 0u);
}

}  // namespace surge::test
