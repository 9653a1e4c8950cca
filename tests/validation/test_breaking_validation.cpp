// Issue 7: the incipient breaking point of the founding flume's solitary wave (H = 0.025 m
// on h = 0.05 m, H/h = 0.5) on its 1:10 slope, without the boulder
// (examples/flume2d_coarse_noboulder.xml, dp 2.5 mm), by `surge post breaking`.
//
// The wave must break on the slope, between its toe (x = 1.65 m) and the still-water
// shoreline (x = 2.15 m): it cannot break on the flat bed (H/h = 0.5 is below the
// solitary-wave limit 0.78, and on the flat the crest velocity stays near c H/(h + H) = c/3),
// and a solitary wave on a 1:10 slope plunges before the shoreline (Grilli, Svendsen &
// Subramanya 1997: slope parameter S0 = 1.521 s / sqrt(H/h) = 0.215, in their plunging
// range); beyond the still-water shoreline the water is run-up, not a breaking wave.
//
// Label `validation`: the run is 3.5 s of 18 844 particles, ~60 000 steps (1.1e9
// particle-steps, 11 min at one thread on the shared machine, 2026-12-13). Set
// SURGE_BREAKING_CASE=DIR to analyse an existing run of that example (`surge gencase
// examples/flume2d_coarse_noboulder.xml DIR && surge run DIR --tmax 3.5 --no-vtk`).
// Measured (one thread, 2026-12-13, with the 5-output celerity of then): X_b = 2.105 m,
// t_b = 2.255 s, H_b = 0.0178 m, h_b = 0.005 m; no overhang resolved near t_b. With the
// 11-output celerity (2026-12-18, the breaking case of examples/study/founding2d_dp2.5.xml,
// the same flume run to 3 s): X_b = 2.1215 m, t_b = 2.270 s, H_b = 0.0184 m, h_b = 0.0025 m,
// first overhang at x = 2.139 m, t = 2.28 s.
#include "solitary_wave_check.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>

using namespace surge;
namespace fs = std::filesystem;

TEST(BreakingValidation, SolitaryWaveBreaksOnTheSlopeBeforeTheShoreline) {
    test::TempDir dir;
    fs::path c;
    if (const char* reuse = std::getenv("SURGE_BREAKING_CASE"); reuse && *reuse)
        c = reuse;
    else
        c = test::gencase_and_run(dir.path(), "flume2d_coarse_noboulder.xml", "--tmax 3.5 --threads 2");
    const fs::path json = dir.path() / "breaking.json";
    const auto r = test::run_surge("post breaking '" + c.string() + "' -o '" + json.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::cout << r.output;
    std::ifstream in(json);
    const auto j = nlohmann::json::parse(in);
    const double xb = j["xb"].get<double>();
    RecordProperty("xb_m", std::to_string(xb));
    RecordProperty("tb_s", std::to_string(j["tb"].get<double>()));
    EXPECT_GT(xb, 1.65) << "breaking before the toe of the slope";
    EXPECT_LT(xb, 2.15) << "breaking beyond the still-water shoreline";
    // The still-water level is the 0.05 m filled (the first part's column tops).
    EXPECT_NEAR(j["still_water_level"].get<double>(), 0.05, 0.0025 / 2);
}

// Issue 7, acceptance 2, second half, and issue 18: the same flume scaled up 20 times by
// `surge scale` (dp 0.05 m, the same relative resolution) breaks at X_b'/20 within 2 % of
// the small flume's X_b (issue 7 asked 5 %, the founding study 2 %). Froude similarity makes the discrete problem itself similar (lengths x S,
// times x sqrt S, the artificial viscosity alpha h c0 / 8 x S^1.5 as Froude asks), so only
// the detection's sampling (TimeOut x sqrt S: the same outputs) and round-off separate the
// two. SURGE_BREAKING_CASE and SURGE_BREAKING_CASE_S20 analyse existing runs (the large one:
// `surge scale examples/flume2d_coarse_noboulder.xml 20 -o big.xml && surge gencase big.xml
// DIR && surge run DIR --tmax 15.652475842 --no-vtk`). Measured 2026-12-13: X_b = 2.1050 m,
// X_b'/20 = 2.1114 m (+0.30 %), t_b = 2.2548 s, t_b'/sqrt 20 = 2.2717 s. On 2026-12-18, with
// the solver of then, the 5-output celerity gave 2.0822 and 2.0002 m (-3.9 %); the
// 11-output one gives 2.1215 and 2.1151 m (-0.30 %), t_b 2.270 and 2.260 s.
TEST(BreakingValidation, TwentyTimesLargerFlumeBreaksAtTwentyTimesTheDistance) {
    const double S = 20;
    test::TempDir dir;
    auto xb_of = [&](const fs::path& c, const char* name) {
        const fs::path json = dir.path() / (std::string(name) + ".json");
        const auto r = test::run_surge("post breaking '" + c.string() + "' -o '" + json.string() + "'");
        EXPECT_EQ(r.exit_code, 0) << r.output;
        std::cout << name << ": " << r.output;
        std::ifstream in(json);
        return nlohmann::json::parse(in)["xb"].get<double>();
    };
    fs::path small, big;
    if (const char* reuse = std::getenv("SURGE_BREAKING_CASE"); reuse && *reuse)
        small = reuse;
    else
        small = test::gencase_and_run(dir.path(), "flume2d_coarse_noboulder.xml", "--tmax 3.5 --threads 2");
    if (const char* reuse = std::getenv("SURGE_BREAKING_CASE_S20"); reuse && *reuse) {
        big = reuse;
    } else {
        const fs::path xml = dir.path() / "big.xml";
        auto r = test::run_surge("scale '" + test::example("flume2d_coarse_noboulder.xml").string() + "' 20 -o '" +
                                 xml.string() + "'");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        big = dir.path() / "big";
        r = test::run_surge("gencase '" + xml.string() + "' '" + big.string() + "' --quiet");
        ASSERT_EQ(r.exit_code, 0) << r.output;
        r = test::run_surge("run '" + big.string() + "' --no-vtk --threads 2 --tmax " + std::to_string(3.5 * std::sqrt(S)));
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    const double xb = xb_of(small, "scale 1"), xb20 = xb_of(big, "scale 20");
    RecordProperty("xb_m", std::to_string(xb));
    RecordProperty("xb20_over_20_m", std::to_string(xb20 / S));
    EXPECT_NEAR(xb20 / S, xb, 0.02 * xb);
}
