// Issue 3 acceptance 1 and 2 at full resolution (label `validation`; minutes each).
#include "../solver/shifting_checks.hpp"
#include "../solver/validation_checks.hpp"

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
    test::expect_still(r, "mDBC dp=0.01", 0.02, 0.01 / 2, 0.01);
}

// The same with DBC must stay stable (no exclusion, water at rest to the DBC wall gap).
TEST(SolverValidation, StillTankDbcStable) {
    const auto r = test::run_still_tank(1.0, 0.01, 1, 2.0, 0.01);
    test::expect_still(r, "DBC dp=0.01", 0.05, 1.5 * 0.01, 0.05);
}

// Dam break L = 0.25 m in a 2 m x 0.75 m tank, dp = 0.005, DBC.
TEST(SolverValidation, DamBreakFront) {
    const auto r = test::run_dam_break(0.25, 2.0, 0.75, 0.005);
    test::expect_front_near_dualsphysics(r, "L/dp=50", 0.05);
    test::expect_front_near_koshizuka_oka(r, "L/dp=50", 0.20);
    test::expect_dam_break_kept(r);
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
    test::expect_front_near_dualsphysics(on, "L/dp=50 with shifting", 0.05);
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
    test::expect_still(r, "mDBC dp=0.01, RiemannSolver 1", 0.02, 0.01 / 2, 0.01);
    EXPECT_EQ(r.mass_final, r.mass_initial);
}

TEST(SolverValidation, DamBreakFrontRiemann) {
    const auto r = test::run_dam_break(0.25, 2.0, 0.75, 0.005, {}, riemann_laminar);
    test::expect_front_near_dualsphysics(r, "L/dp=50, RiemannSolver 1", 0.05);
    test::expect_dam_break_kept(r);
}
