// Issue 3 acceptance 1 and 2 at full resolution (label `validation`; minutes each).
#include "../solver/shifting_checks.hpp"
#include "../solver/solver_probes.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace surge;

// Still water, 1 m x 1 m, dp = 0.01, mDBC, 2 s. Artificial viscosity alpha = 0.05: the
// square start lattice relaxes and with alpha = 0.01 (the dam-break setting) single
// particles near the floor keep ~0.015-0.02 sqrt(gH) after 2 s (measured), above the
// 0.01 criterion; alpha = 0.05 damps that lattice noise (its effective kinematic viscosity
// alpha h c0 / 8 ~ 4e-3 m^2/s leaves the hydrostatic state untouched).
TEST(SolverValidation, StillTankMdbc) {
    const auto r = test::run_still_tank(1.0, 0.01, 2, 2.0, 0.05);
    std::printf("still tank mDBC dp=0.01: p errors %+.4f %+.4f %+.4f, surface %+.5f m, "
                "vmax/sqrt(gH) %.4f, steps %llu\n",
                r.p_err[0], r.p_err[1], r.p_err[2], r.surface_shift, r.vmax_ratio,
                (unsigned long long)r.steps);
    for (double e : r.p_err) EXPECT_LT(std::fabs(e), 0.02);
    EXPECT_LT(std::fabs(r.surface_shift), 0.01 / 2);
    EXPECT_LT(r.vmax_ratio, 0.01);
    EXPECT_EQ(r.excluded, 0u);
}

// The same with DBC must stay stable (no exclusion, water at rest to the DBC wall gap).
TEST(SolverValidation, StillTankDbcStable) {
    const auto r = test::run_still_tank(1.0, 0.01, 1, 2.0, 0.01);
    std::printf("still tank DBC dp=0.01: p errors %+.4f %+.4f %+.4f, surface %+.5f m, "
                "vmax/sqrt(gH) %.4f\n",
                r.p_err[0], r.p_err[1], r.p_err[2], r.surface_shift, r.vmax_ratio);
    for (double e : r.p_err) EXPECT_LT(std::fabs(e), 0.05);
    EXPECT_LT(std::fabs(r.surface_shift), 1.5 * 0.01);
    EXPECT_LT(r.vmax_ratio, 0.05);
    EXPECT_EQ(r.excluded, 0u);
}

// Dam break L = 0.25 m in a 2 m x 0.75 m tank, dp = 0.005, DBC.
TEST(SolverValidation, DamBreakFront) {
    const auto r = test::run_dam_break(0.25, 2.0, 0.75, 0.005);
    for (int i = 0; i < 6; ++i) {
        const double T = 0.5 * (i + 1);
        std::printf("dam break L/dp=50: T=%.1f Z/L=%.3f DualSPHysics %.2f (%+.1f%%)\n", T,
                    r.front[i], test::kDamDualSph[i],
                    100 * (r.front[i] / test::kDamDualSph[i] - 1));
        EXPECT_NEAR(r.front[i] / test::kDamDualSph[i], 1.0, 0.05) << "T=" << T;
    }
    for (int i = 0; i < 7; ++i) {
        std::printf("dam break L/dp=50: T=%.3f Z/L=%.3f Koshizuka & Oka %.3f (%+.1f%%)\n",
                    test::kKoT[i], r.front_ko[i], test::kKoZ[i],
                    100 * (r.front_ko[i] / test::kKoZ[i] - 1));
        EXPECT_NEAR(r.front_ko[i] / test::kKoZ[i], 1.0, 0.20) << "T=" << test::kKoT[i];
    }
    EXPECT_EQ(r.mass_final, r.mass_initial);
    EXPECT_EQ(r.excluded, 0u);
    EXPECT_EQ(r.through_wall, 0u);
}

// Particle shifting (issue 14; shifting_checks.hpp): the still tank of StillTankMdbc
// stays within the issue-3 tolerances, with every particle kept.
TEST(SolverValidation, StillTankMdbcWithShifting) {
    const auto r = test::run_still_tank(1.0, 0.01, 2, 2.0, 0.05, test::kShiftFull);
    test::expect_still_with_shifting(r, "mDBC dp=0.01", 0.02, 0.01 / 2, 0.01);
}

// The dam break of DamBreakFront with and without shifting: front within 3 % (issue 14),
// and with shifting still within 5 % of DualSPHysics.
TEST(SolverValidation, DamBreakFrontUnchangedByShifting) {
    const auto off = test::run_dam_break(0.25, 2.0, 0.75, 0.005);
    const auto on = test::run_dam_break(0.25, 2.0, 0.75, 0.005, test::kShiftFull);
    test::expect_front_unchanged(off, on, "L/dp=50");
    for (int i = 0; i < 6; ++i)
        EXPECT_NEAR(on.front[i] / test::kDamDualSph[i], 1.0, 0.05) << "T=" << 0.5 * (i + 1);
}

// The Riemann scheme (RiemannSolver 1, issue 14 point 3; docs/solver.md) with the water's
// laminar viscosity in place of the artificial one, and the case's DensityDT: the still
// tank and the dam break of the tests above, with their tolerances.
namespace {
void riemann_laminar(CaseModel& m) {
    m.parameters.riemann_solver = 1;
    m.parameters.visco_treatment = 3;
    m.parameters.visco = 1e-6;
}
}  // namespace

TEST(SolverValidation, StillTankMdbcRiemann) {
    const auto r = test::run_still_tank(1.0, 0.01, 2, 2.0, 0.05, {}, riemann_laminar);
    std::printf("still tank mDBC Riemann dp=0.01: p errors %+.4f %+.4f %+.4f, surface %+.5f m, "
                "vmax/sqrt(gH) %.4f, steps %llu\n",
                r.p_err[0], r.p_err[1], r.p_err[2], r.surface_shift, r.vmax_ratio,
                (unsigned long long)r.steps);
    for (double e : r.p_err) EXPECT_LT(std::fabs(e), 0.02);
    EXPECT_LT(std::fabs(r.surface_shift), 0.01 / 2);
    EXPECT_LT(r.vmax_ratio, 0.01);
    EXPECT_EQ(r.excluded, 0u);
    EXPECT_EQ(r.mass_final, r.mass_initial);
}

TEST(SolverValidation, DamBreakFrontRiemann) {
    const auto r = test::run_dam_break(0.25, 2.0, 0.75, 0.005, {}, riemann_laminar);
    for (int i = 0; i < 6; ++i) {
        const double T = 0.5 * (i + 1);
        std::printf("dam break Riemann L/dp=50: T=%.1f Z/L=%.3f DualSPHysics %.2f (%+.1f%%)\n", T,
                    r.front[i], test::kDamDualSph[i], 100 * (r.front[i] / test::kDamDualSph[i] - 1));
        EXPECT_NEAR(r.front[i] / test::kDamDualSph[i], 1.0, 0.05) << "T=" << T;
    }
    EXPECT_EQ(r.mass_final, r.mass_initial);
    EXPECT_EQ(r.excluded, 0u);
    EXPECT_EQ(r.through_wall, 0u);
}
