// What the runs with particle shifting must show (issue 14), shared by the coarse tests
// (test_physics_coarse.cpp) and the full-resolution ones (tests/validation).
#pragma once

#include "solver_probes.hpp"
#include "validation_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace surge::test {

// DualSPHysics' usual 2-D setting: Shifting 3 (full, the walls enter ∇C), ShiftCoef −2,
// ShiftTFS 1.5.
inline const ShiftSetting kShiftFull{3, 1.5};

// The still tank within the given criteria, and every particle kept: shifting moves
// particles, it never adds or removes one, so count and fluid mass are those of the start.
inline void expect_still_with_shifting(const StillTankResult& r, const char* label,
                                       double p_tol, double surface_tol, double v_tol) {
    const std::string with = std::string(label) + ", Shifting 3 TFS 1.5";
    expect_still(r, with.c_str(), p_tol, surface_tol, v_tol);
    std::printf("still tank %s: fluid %zu -> %zu, mass %.6g -> %.6g kg/m\n", with.c_str(),
                r.fluid_initial, r.fluid_final, r.mass_initial, r.mass_final);
    EXPECT_EQ(r.fluid_final, r.fluid_initial);
    EXPECT_EQ(r.mass_final, r.mass_initial);
}

// The dam-break front with shifting within 3 % of the one without (issue 14) at every
// T = 0.5 … 3.0, mass exact, nothing excluded or through a wall.
inline void expect_front_unchanged(const DamBreakResult& off, const DamBreakResult& on,
                                   const char* label) {
    for (int i = 0; i < 6; ++i) {
        const double T = 0.5 * (i + 1);
        std::printf("dam break %s: T=%.1f Z/L shifting off %.3f on %.3f (%+.2f%%), "
                    "DualSPHysics %.2f\n", label, T, off.front[i], on.front[i],
                    100 * (on.front[i] / off.front[i] - 1), kDamDualSph[i]);
        EXPECT_NEAR(on.front[i] / off.front[i], 1.0, 0.03) << "T=" << T;
    }
    expect_dam_break_kept(on);
}

}  // namespace surge::test
