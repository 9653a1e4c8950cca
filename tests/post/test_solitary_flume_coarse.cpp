// Issue 4, acceptance 2 (coarse variant) and acceptance 3 on a real wave:
// examples/flat_flume2d_coarse.xml (dp = 2.5 mm, H/dp = 10) through `surge gencase` and
// `surge run`, the in-run gauges against the Boussinesq solitary wave, and `surge post
// gauges` against the in-run gauges on the same run.
//
// In the default suite (tests/post: it is also the end-to-end check of `surge post gauges`).
//
// Tolerances of the coarse run, from the fine validation's 3 % crest, 2 % celerity and 5 %
// profile RMS at H/dp = 20 (tests/validation/test_solitary_flume.cpp). The coarse case is the
// same model on a lattice twice as coarse: its alpha and delta are halved so that the
// numerical viscosity alpha c0 h / 8 and density diffusivity delta h c0 equal the fine run's.
//  - Crest: 12 % = 3 % x 2^2, the fine tolerance under second-order convergence (the Wendland
//    kernel interpolation error is O(h^2)). First order (6 %) does not hold: the coarse
//    wave loses 5 % of H in its first 0.25 m, the fine one none, so the error falls by far
//    more than 2 from dp 2.5 to 1.25 mm (measured 2026-12-13: crest at x = 0.6 m 5.4 % low by
//    the largest sample, 3.7 % with CFL 0.2001, 6.4-6.9 % by a sech^2 fit of the top; fine
//    run 0.2 %; docs/waves.md).
//  - Celerity: 4 % = 2 % + 12 % / 6. The speed of a solitary wave is sqrt(g(h + H)), so a
//    crest low by e costs e H / (2(h + H)) = e / 6 of it; the rest is the fine tolerance.
//  - Profile RMS: 12 % = 5 % + 0.6 x 12 %. A crest low by e with the right shape differs from
//    the sech^2 profile by e H sech^2, whose RMS over eta > 0.1 H is 0.60 e H
//    (sqrt of the mean of sech^4 over |theta| < acosh(sqrt 10)).
// These still catch a wrong wave: one travelling at sqrt(g h) is 18 % slow. The paddle
// itself is held to its formulas by tests/solver/test_solitary_paddle.cpp. The run is 3.8e8
// particle-steps, about 2 min on 2 cores.
#include "solitary_wave_check.hpp"

#include <gtest/gtest.h>

#include <map>

using namespace surge;
namespace fs = std::filesystem;

// One test, one run (~3.8e8 particle-steps): ctest starts every test in its own process, so
// two tests sharing a fixture would make the run twice.
// SURGE_FLAT_FLUME_COARSE_CASE=DIR analyses an existing finished run of the coarse flume
// (made with `surge gencase examples/flat_flume2d_coarse.xml DIR && surge run DIR`).
TEST(CoarseFlume, SolitaryWaveAndPostGaugesOnOneRun) {
    test::TempDir dir;
    const fs::path casedir = test::reused_or_new_run("SURGE_FLAT_FLUME_COARSE_CASE", dir.path(),
                                                     "flat_flume2d_coarse.xml", "--threads 2");
    // Acceptance 2 (coarse variant).
    const test::SolitaryResult r = test::analyse_flat_flume(casedir);
    test::record_solitary(r);
    EXPECT_LT(r.crest_error, 0.12);
    EXPECT_LT(r.celerity_error, 0.04);
    EXPECT_LT(r.rms_over_H, 0.12);
    EXPECT_GE(r.crest_samples, 20);   // the crest (eta > 0.1 H) lasts ~0.35 s: ~170 samples

    // Acceptance 3: `surge post gauges` against the in-run gauge on the same run.
    const double dp = 0.0025;
    const auto pg = test::run_surge("post gauges '" + casedir.string() + "' --x 0.6 --x 1.1 -o '" +
                                   (dir.path() / "post.csv").string() + "'");
    ASSERT_EQ(pg.exit_code, 0) << pg.output;
    const test::GaugeSeries p6 = [&] {
        // Column 2 of the post CSV is x = 0.6; read it as a two-column series.
        std::ifstream in(dir.path() / "post.csv");
        std::string line;
        std::getline(in, line);
        test::GaugeSeries g;
        while (std::getline(in, line)) {
            std::stringstream ss(line);
            std::string t, a;
            std::getline(ss, t, ',');
            std::getline(ss, a, ',');
            if (a.empty()) continue;
            g.t.push_back(std::stod(t));
            g.z.push_back(std::stod(a));
        }
        return g;
    }();
    const test::GaugeSeries run6 = test::read_gauge_csv(casedir / "out/gauges/x0.6.csv");
    std::map<double, double> by_time;
    for (std::size_t i = 0; i < run6.t.size(); ++i) by_time[run6.t[i]] = run6.z[i];
    int matched = 0;
    double worst = 0;
    for (std::size_t i = 0; i < p6.t.size(); ++i) {
        auto it = by_time.find(p6.t[i]);
        if (it == by_time.end()) continue;
        ++matched;
        worst = std::max(worst, std::abs(p6.z[i] - it->second));
    }
    std::cout << "post vs in-run gauge at x = 0.6: " << matched << " common times, worst "
              << worst << " m (dp/4 = " << dp / 4 << ")\n";
    EXPECT_GE(matched, 80);   // TimeOut 0.02 over 1.74 s: 88 parts
    EXPECT_LT(worst, dp / 4);
}
