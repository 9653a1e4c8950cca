// Coarse variants of the physics acceptance runs of issue 3 (the full ones are in
// tests/validation, label `validation`).
#include "shifting_checks.hpp"
#include "validation_checks.hpp"

#include <gtest/gtest.h>

#include <cstdio>

using namespace surge;

// Acceptance 1, coarse: 0.4 m x 0.4 m at dp = 0.02 (H/dp = 20 instead of 100), 2 s.
// Tolerances: the hydrostatic pressure error of WCSPH comes mainly from the boundary
// (the wall sits at a distance of order dp/2 from where the kernel sees it) and the weak
// compressibility; both scale with dp/H, 5x larger here than at dp = 0.01, but the level at
// dp = 0.01 is a fraction of the 2 % criterion, so 3 % is kept. The surface criterion stays
// dp/2 (it is already relative to dp). Spurious velocities are the particle-disorder noise
// of a lattice relaxing; in units of sqrt(gH) they fall with the number of particles over
// the depth, and at H/dp = 20 we allow 0.03 (3x the fine criterion).
TEST(PhysicsCoarse, StillTankMdbcHydrostatic) {
    const auto r = test::run_still_tank(0.4, 0.02, 2, 2.0);
    test::expect_still(r, "mDBC dp=0.02", 0.03, 0.02 / 2, 0.03);
}

TEST(PhysicsCoarse, StillTankDbcStable) {
    const auto r = test::run_still_tank(0.4, 0.02, 1, 2.0);
    // "Stable": nothing excluded, no blow-up, the water stays at rest to the order of the
    // DBC wall gap (~h, so the surface may sit up to ~1.5 dp higher) and the pressure to
    // 5 %.
    test::expect_still(r, "DBC dp=0.02", 0.05, 1.5 * 0.02, 0.05);
}

// Acceptance 2, coarse: L = 0.1 m at dp = 0.005 (L/dp = 20 instead of 50).
// The measured front is a particle centre, dp/2 behind the fluid edge: at L/dp = 20 that is
// 2.5 % of Z/L, on top of the resolution error (first order in dp/L for the front of a
// thin tongue); we allow 10 % against DualSPHysics (at L/dp = 50) and keep 20 %
// against Koshizuka & Oka.
TEST(PhysicsCoarse, DamBreakFront) {
    const auto r = test::run_dam_break(0.1, 0.8, 0.3, 0.005);
    test::expect_front_near_dualsphysics(r, "L/dp=20", 0.10);
    test::expect_front_near_koshizuka_oka(r, "L/dp=20", 0.20);
    test::expect_dam_break_kept(r);
}

// The coarse still tank of StillTankMdbcHydrostatic with shifting (shifting_checks.hpp):
// water at rest has |v| ≈ 0 and so almost no shift (δr ∝ |v|), and the tank must stay
// what it was within the same tolerances.
TEST(PhysicsCoarse, StillTankMdbcWithShiftingStaysStill) {
    const auto r = test::run_still_tank(0.4, 0.02, 2, 2.0, 0.01, test::kShiftFull);
    test::expect_still_with_shifting(r, "mDBC dp=0.02", 0.03, 0.02 / 2, 0.03);
}

// The coarse dam break with and without shifting: the front (third-furthest fluid
// particle within 3 dp of the floor, as DamBreakFront) within 3 % (issue 14) at every
// T = 0.5 … 3.0. Shifting acts on particle disorder, at most 0.1 dp a step, and with the
// free-surface threshold not on the surface particles that make the front, so it must
// not move the front by more than the 3 % the issue allows (at L/dp = 20 one dp is 5 %
// of L, so 3 % of Z/L ≈ 1.1 … 4 is 0.7 … 2.4 dp). Mass exact, nothing excluded.
TEST(PhysicsCoarse, DamBreakFrontUnchangedByShifting) {
    const auto off = test::run_dam_break(0.1, 0.8, 0.3, 0.005);
    const auto on = test::run_dam_break(0.1, 0.8, 0.3, 0.005, test::kShiftFull);
    test::expect_front_unchanged(off, on, "L/dp=20");
}
