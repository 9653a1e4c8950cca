// tests/gencase/cases/CaseInclinedPeriodic_Def.xml (an inclined channel, periodic in x with
// XPeriodicIncZ = 0.04 m, the bed's fall over the period) in the default suite: gencase
// and 0.2 s of run, the water moving along the bed at 0.5 m/s so that a quarter of it
// crosses the seam. The layout repeats every 10 columns moved 1 dp down, and the period
// with its increment continues that pattern, so the seam is just another place in the
// channel: the water there moves as in the middle, and every particle stays at its height
// above the bed, also those that crossed. Without the increment (a seam 4 dp high, or a
// particle brought back 4 dp too low) both checks fail by the step's size: run so, 47
// particles moved more than 2 dp across the bed by 0.2 s (up to 7 dp) and the strips'
// mean velocities differed by 0.14 m/s along the bed and 0.22 m/s across it (measured).
// The run stops at 0.2 s because the impulsively started layer over a no-slip bed turns
// unsteady later: from 0.25 s on, any two strips of the channel, the seam's or not, drift
// apart (by 0.01 m/s at 0.3 s, 0.05 m/s at 0.4 s; measured), rounding differences growing
// into real ones.
#include "solitary_wave_check.hpp"
#include "surge/core/case_model.hpp"
#include "surge/post/parts.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace surge;

namespace {
const double kDp = 0.01, kNorm = std::sqrt(1.01);
// Height above the bed's top face z = -0.1 x + 0.0005, normal to it.
double height(double x, double z) { return (z + 0.1 * x - 0.0005) / kNorm; }
// Velocity along the bed (down-slope, +x) and normal to it.
double along(double vx, double vz) { return (vx - 0.1 * vz) / kNorm; }
double normal(double vx, double vz) { return (0.1 * vx + vz) / kNorm; }
}  // namespace

TEST(InclinedPeriodicCase, SeamMovesWaterAsTheMiddleOfTheChannel) {
    test::TempDir d;
    const auto c = test::gencase_and_run_file(d.path(), test::source_dir() / "tests/gencase/cases/CaseInclinedPeriodic_Def.xml",
                                              "--tmax 0.2 --tout 0.2 --threads 1");
    const post::RunFolder run(c);
    ASSERT_EQ(run.part_files().size(), 2u);
    const post::Part first = run.read(0), last = run.read(1);
    ASSERT_GT(last.time, 0.19);
    std::map<std::uint32_t, double> h0, x0;
    for (std::size_t i = 0; i < first.size(); ++i)
        if (first.type[i] == ParticleType::Fluid) {
            h0[first.id[i]] = height(first.pos[3 * i], first.pos[3 * i + 2]);
            x0[first.id[i]] = first.pos[3 * i];
        }
    ASSERT_EQ(h0.size(), 400u);   // 40 columns of 10
    std::size_t fluid = 0, crossed = 0;
    double seam_u = 0, mid_u = 0, seam_w = 0, mid_w = 0;
    int seam_n = 0, mid_n = 0;
    for (std::size_t i = 0; i < last.size(); ++i) {
        if (last.type[i] != ParticleType::Fluid) continue;
        ++fluid;
        const double x = last.pos[3 * i], z = last.pos[3 * i + 2];
        const double vx = last.vel[3 * i], vz = last.vel[3 * i + 2];
        // Each particle stays at its height above the bed: in a uniform layer with gravity
        // normal to the bed only the particles' jitter moves them across it (under a dp in
        // 0.2 s); a crossing without the increment moves one by 4 dp / sqrt(1.01).
        EXPECT_NEAR(height(x, z), h0[last.id[i]], 2 * kDp) << "particle " << last.id[i] << " at x " << x;
        crossed += x < x0[last.id[i]] - 0.1;   // came back through the lower edge
        // Strips one pattern (10 columns) wide: across the seam (x >= 0.345 or x < 0.045)
        // and in the middle (0.145 <= x < 0.245).
        const bool seam = x >= 0.345 || x < 0.045, mid = x >= 0.145 && x < 0.245;
        if (seam) seam_u += along(vx, vz), seam_w += normal(vx, vz), ++seam_n;
        if (mid) mid_u += along(vx, vz), mid_w += normal(vx, vz), ++mid_n;
    }
    EXPECT_EQ(fluid, 400u);          // none lost through the seam
    EXPECT_GT(crossed, 80u);         // the seam was crossed (0.2 s at ~0.48 m/s: 0.1 m of 0.4)
    ASSERT_GT(seam_n, 60);
    ASSERT_GT(mid_n, 60);
    seam_u /= seam_n, mid_u /= mid_n, seam_w /= seam_n, mid_w /= mid_n;
    RecordProperty("seam_u", std::to_string(seam_u));
    RecordProperty("mid_u", std::to_string(mid_u));
    // The layer keeps most of its speed (the no-slip bed's Stokes layer slows it by ~10 %).
    EXPECT_GT(mid_u, 0.3);
    // The two strips are the same place of a translation-invariant channel, so in exact
    // arithmetic their mean velocities are equal (they agree to 1e-3 m/s, measured); 2 % of
    // the 0.5 m/s leaves rounding room and is a fourteenth of what the missing increment does.
    EXPECT_NEAR(seam_u, mid_u, 0.01);
    EXPECT_NEAR(seam_w, mid_w, 0.01);
}
