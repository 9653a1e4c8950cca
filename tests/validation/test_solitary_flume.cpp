// Issue 4, acceptance 2 (ctest label `validation`): examples/flat_flume2d.xml, h = 0.05 m,
// H = 0.025 m, dp = 1.25 mm (H/dp = 20 as in the founding study): the crest 0.5 m from the
// paddle within 3 % of H, the celerity between gauges 0.5 m apart within 2 % of
// sqrt(g(h + H)), the RMS difference from the sech^2 profile over the crest (eta > 0.1 H)
// below 5 % of H. About 4x the particles and 2x the steps of the coarse run.
#include "solitary_wave_check.hpp"

#include <gtest/gtest.h>


using namespace surge;

TEST(SolitaryFlumeValidation, FineFlatFlumeMatchesBoussinesqSolitaryWave) {
    // SURGE_FLAT_FLUME_CASE=DIR analyses a finished run of examples/flat_flume2d.xml (made with
    // `surge gencase examples/flat_flume2d.xml DIR && surge run DIR`, ~15 min on 2 cores).
    test::TempDir d;
    const auto c = test::reused_or_new_run("SURGE_FLAT_FLUME_CASE", d.path(), "flat_flume2d.xml", "");
    const test::SolitaryResult r = test::analyse_flat_flume(c);
    test::record_solitary(r);
    EXPECT_LT(r.crest_error, 0.03);
    EXPECT_LT(r.celerity_error, 0.02);
    EXPECT_LT(r.rms_over_H, 0.05);
}
