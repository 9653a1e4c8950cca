// examples/regular_waves2d.xml (a piston making regular waves, a damping zone, gauges) in
// the default suite: gencase and 0.2 s of run. The piston's particles stand where the
// paddle theory puts them at the last part's time (to float precision of the part file),
// and the gauge 0.25 m ahead of the piston has not yet seen the ramped wave (within 1 mm of
// still water). The full validation is tests/validation/test_wavemaker_validation.cpp.
#include "piston_check.hpp"
#include "solitary_wave_check.hpp"
#include "surge/post/parts.hpp"
#include "surge/solver/waves/piston_regular.hpp"

#include <gtest/gtest.h>

using namespace surge;

TEST(RegularWavesCase, PistonFollowsTheTheoryInAShortRun) {
    test::TempDir d;
    const auto c = test::gencase_and_run(d.path(), "regular_waves2d.xml", "--tmax 0.2 --tout 0.1 --threads 2");
    const post::RunFolder run(c);
    ASSERT_GE(run.part_files().size(), 3u);
    const post::Part first = run.read(0), last = run.read(run.part_files().size() - 1);
    const CaseModel& m = run.config();
    ASSERT_EQ(m.regular_pistons.size(), 1u);
    ASSERT_EQ(m.damping.size(), 1u);
    const solver::RegularPaddle paddle = solver::regular_paddle(m.regular_pistons[0], 9.81);
    const double x = paddle.displacement(last.time);
    ASSERT_GT(std::abs(x), 1e-4) << "the paddle has hardly moved by t = " << last.time;
    EXPECT_EQ(test::expect_pistons_moved(first, last, x), 200u);
    const test::GaugeSeries g = test::read_gauge_csv(c / "out/gauges/x0.35.csv", 1e9);
    ASSERT_GE(g.z.size(), 30u);
    for (double z : g.z) EXPECT_NEAR(z, g.z.front(), 1e-3);
}
