// Issue 5 in the default suite (each well under a minute on 2 cores): coarse variants of
// acceptance 2 and 3 through `surge gencase` and `surge run`, and the coupling's determinism
// (1 vs 2 threads, restart). The full-size acceptance runs are in tests/validation.
#include "floating_run_check.hpp"

#include "surge/post/floating.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace surge;
namespace fs = std::filesystem;

TEST(FloatingRuns, CoarseBoxOfHalfDensitySettlesAtHalfDraft) {
    // examples/floating_box2d_coarse.xml: dp 1 cm, the 5 cm box is 5 particles across.
    // The fluid's pressure acts on the body's particles through a layer about one spacing
    // thick, so the draft error is first order in dp/H: the 3 % of acceptance 2 at dp/H = 0.1
    // (validation) becomes 6 % at dp/H = 0.2. Measured over 0.5..1.5 s (~3 periods).
    test::TempDir dir;
    const fs::path c = test::gencase_and_run(dir.path(), "floating_box2d_coarse.xml", "--threads 2");
    const double H = 0.05;
    const double d = test::settled_draft(c, H, 0.05, 0.4, 0.1, 0.5);
    RecordProperty("draft_mm", std::to_string(1e3 * d));
    std::cout << "coarse draft " << 1e3 * d << " mm (expected 25), error " << 100 * (d / (H / 2) - 1) << " %\n";
    EXPECT_NEAR(d, H / 2, 0.06 * H / 2);
}

TEST(FloatingRuns, BoulderOnSubmergedSlopeHoldsShortRun) {
    // examples/boulder_slope2d.xml over 0.05 s (the full 2 s is in tests/validation): with
    // Kfric 0.6 >> tan(5.7 deg) nothing may move it, so the same dp/10 bound applies.
    test::TempDir dir;
    const fs::path c = test::gencase_and_run(dir.path(), "boulder_slope2d.xml", "--threads 2 --tmax 0.05");
    const auto cs = test::floating_centres(c);
    ASSERT_GE(cs.size(), 5u);
    const auto p0 = cs.begin()->second;
    double maxd = 0;
    for (const auto& [t, p] : cs) maxd = std::max(maxd, std::hypot(p.first - p0.first, p.second - p0.second));
    std::cout << "boulder max displacement in 0.05 s: " << 1e3 * maxd << " mm\n";
    EXPECT_LT(maxd, 0.0025 / 10);
    const auto s = post::summarize_floating(c);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0].mode, "none");
    EXPECT_EQ(s[0].mkbound, 20);
    EXPECT_EQ(s[0].name, "boulder");   // execution/special/chrono bodyfloating@id
    EXPECT_FALSE(s[0].still_moving) << s[0].final_speed;
}

TEST(FloatingRuns, BitIdenticalAcrossThreadsAndRestart) {
    test::TempDir dir;
    const fs::path a = dir.path() / "a", b = dir.path() / "b", r = dir.path() / "r";
    for (const fs::path& c : {a, b, r}) {
        auto g = test::run_surge("gencase '" + test::example("floating_box2d_coarse.xml").string() + "' '" + c.string() + "'");
        ASSERT_EQ(g.exit_code, 0) << g.output;
    }
    auto run = [](const fs::path& c, const std::string& args) {
        auto x = test::run_surge("run '" + c.string() + "' --no-vtk " + args);
        EXPECT_EQ(x.exit_code, 0) << x.output;
    };
    run(a, "--threads 1 --tmax 0.2 --tout 0.02");
    run(b, "--threads 2 --tmax 0.2 --tout 0.02");
    run(r, "--threads 2 --tmax 0.1 --tout 0.02");
    run(r, "--threads 2 --tmax 0.2 --restart");
    const std::string fa = test::slurp(a / "out" / "floating.csv");
    EXPECT_GE(std::count(fa.begin(), fa.end(), '\n'), 11);
    EXPECT_EQ(fa, test::slurp(b / "out" / "floating.csv"));
    EXPECT_EQ(fa, test::slurp(r / "out" / "floating.csv"));
}
