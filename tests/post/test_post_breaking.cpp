// `surge post breaking` (issue 7): the profile, crest, celerity, kinematic criterion and
// overhang functions on synthetic parts built in code, and the command on a case folder of
// such parts (including its errors).
//
// The synthetic wave: still water h = 0.05 m over a bed at z = 0 (one row of fixed particles
// at z = -dp/2), dp = 2.5 mm, one column of fluid particles per dp whose top particle lies
// dp/2 below eta(x) = h + A sech^2(k (x - x0 - c t)), so the column tops are exact; the
// crest particles move at U(t) = c t / t_star, so u_c = c exactly at t_star, between two
// outputs (TimeOut 0.01 s).
#include "test_cases.hpp"
#include "test_support.hpp"

#include "surge/core/case_file.hpp"
#include "surge/core/errors.hpp"
#include "surge/post/breaking.hpp"
#include "surge/solver/run/part_output.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

using namespace surge;
using namespace surge::post;
namespace fs = std::filesystem;

namespace {

constexpr double kDp = 0.0025, kDepth = 0.05, kA = 0.025, kK = 12.25;   // k = sqrt(3A/4h^3)
constexpr double kC = 0.8, kX0 = 0.3, kTStar = 0.1234, kDt = 0.01;
constexpr double kLength = 1.2;

void add(Part& p, double x, double z, float vx, ParticleType type) {
    p.id.push_back(static_cast<std::uint32_t>(p.id.size()));
    p.pos.insert(p.pos.end(), {x, 0.0, z});
    p.vel.insert(p.vel.end(), {vx, 0.f, 0.f});
    p.rho.push_back(1000.f);
    p.press.push_back(0.f);
    p.type.push_back(type);
    p.mk.push_back(type == ParticleType::Fluid ? 1 : 11);
}

double eta(double x, double xc, double a = kA) {
    const double s = 1 / std::cosh(kK * (x - xc));
    return kDepth + a * s * s;
}

// The synthetic wave at time t with crest speed U (particles under the crest: U sech^2,
// the deeper ones 0.9 of the top particle's velocity); amplitude 0: still water.
Part wave_part(double t, double U, int index = 0, double amplitude = kA) {
    Part p;
    p.time = t;
    p.index = index;
    p.dim = 2;
    const double xc = kX0 + kC * t;
    const int n = static_cast<int>(std::round(kLength / kDp));
    for (int i = 0; i < n; ++i) {
        const double x = (i + 0.5) * kDp;
        add(p, x, -kDp / 2, 0.f, ParticleType::Fixed);
        const double s = 1 / std::cosh(kK * (x - xc));
        const float top_u = static_cast<float>(U * s * s);
        for (double z = eta(x, xc, amplitude) - kDp / 2, f = 1; z > 0; z -= kDp, f = 0.9)
            add(p, x, z, static_cast<float>(f * top_u), ParticleType::Fluid);
    }
    return p;
}

double U_of(double t) { return kC * t / kTStar; }

std::vector<CrestSample> samples_of(int count, double (*U)(double)) {
    std::vector<CrestSample> s;
    for (int k = 0; k < count; ++k) {
        const double t = k * kDt;
        s.push_back(measure_crest(wave_part(t, U(t), k), kDp, 0.0, 0.1, kLength - 0.01, kDepth, 0.1));
    }
    return s;
}

}  // namespace

TEST(PostBreakingProfile, ColumnTopsAreTheSurfaceAndDropletsAreIgnored) {
    Part p = wave_part(0, 0);
    const double x = 0.8 + 0.5 * kDp;   // far from the crest: still water
    add(p, x, 0.09, 0.f, ParticleType::Fluid);   // a lone droplet 4 cm above the water
    const Columns cols = fluid_columns(p, kDp, 0, kLength);
    const Profile prof = surface_profile(p, cols, kDp);
    const std::size_t k = static_cast<std::size_t>(0.8 / kDp);
    EXPECT_NEAR(prof.x(k), x, 1e-12);
    EXPECT_NEAR(prof.top[k], eta(x, kX0), 1e-12) << "the droplet is not the surface";
    EXPECT_NEAR(prof.top[k / 4], eta(prof.x(k / 4), kX0), 1e-12);
    // The still-water level (median over 0.6..1.1 m, where eta - h < 1e-7) and the bed.
    EXPECT_NEAR(still_water_level(prof, 0.6, 1.1), kDepth, 1e-6);
    EXPECT_NEAR(bed_elevation(p, 0.7, kDp), 0.0, 1e-12);
    EXPECT_TRUE(std::isnan(bed_elevation(p, 5.0, kDp)));
}

TEST(PostBreakingCrest, RefinedCrestWithinAFractionOfTheColumnWidth) {
    // Crest offsets across a column: the highest column alone is up to dp/2 off; the
    // parabola over the cap (eta >= 0.8 eta_c, k x <= 0.48, ~32 columns) of the exact sech^2
    // is off only through the quartic term (2/3)(kx)^4 over a window asymmetric by at most a
    // column, ~(kx)^2/3 = 0.08 of that column's offset: < dp/20.
    for (double frac : {0.0, 0.17, 0.31, 0.5, 0.77}) {
        const double t = frac * kDp / kC;
        const Part p = wave_part(t, 0.5);
        const Columns cols = fluid_columns(p, kDp, 0, kLength);
        const Profile prof = surface_profile(p, cols, kDp);
        const auto c = find_crest(prof, 0.1, 1.0, kDepth, 2 * kDp);
        ASSERT_TRUE(c) << frac;
        EXPECT_NEAR(c->x, kX0 + kC * t, kDp / 20) << frac;
        EXPECT_NEAR(c->top - kDepth, kA, kA * std::pow(kK * kDp / 2, 2)) << frac;
        // The top particle of the crest column moves at U sech^2(k delta), delta <= dp/2.
        EXPECT_NEAR(crest_velocity(p, cols, *c, 2 * kDp), 0.5, 0.5 * std::pow(kK * kDp / 2, 2));
    }
    // A crest on the region's edge (the wave entering), or below 2 dp, is no crest.
    const Part p = wave_part(0, 0);
    const Profile prof = surface_profile(p, fluid_columns(p, kDp, 0, kLength), kDp);
    EXPECT_FALSE(find_crest(prof, kX0 + 0.02, 1.0, kDepth, 2 * kDp));
    EXPECT_FALSE(find_crest(prof, 0.1, 1.0, kDepth, 1.1 * kA));
}

TEST(PostBreakingCelerity, ExactForQuadraticMotionAndBoundedForBinnedCrests) {
    std::vector<double> t;
    std::vector<std::optional<double>> x, binned;
    for (int k = 0; k < 20; ++k) {
        t.push_back(k * kDt + (k % 3) * 1e-5);   // outputs are not exactly evenly spaced
        x.push_back(0.3 + 0.8 * t.back() - 0.6 * t.back() * t.back());
        binned.push_back((std::floor(*x.back() / kDp) + 0.5) * kDp);
    }
    x[10].reset();
    const auto c = crest_celerity(t, x, 2);
    for (std::size_t k = 0; k < t.size(); ++k) {
        const bool expect = k >= 2 && k + 2 < t.size() && (k < 8 || k > 12);
        ASSERT_EQ(c[k].has_value(), expect) << k;
        // The least-squares slope of a quadratic is its derivative at the window's mean time
        // exactly; that lies within 2e-5 s of t_k (the unevenness), so the error is at most
        // 2 q 2e-5 = 2.4e-5 m/s (q = 0.6 m/s^2). Evenly spaced, it would be exact.
        if (expect) {
            EXPECT_NEAR(*c[k], 0.8 - 1.2 * t[k], 2.5e-5) << k;
        }
    }
    // With crests quantised to columns (error <= dp/2 each), the slope's error is at most
    // (dp/2) sum|t - t_k| / sum (t - t_k)^2 = (dp/2) 6 dt / 10 dt^2 = 0.3 dp / dt.
    const auto cb = crest_celerity(t, binned, 2);
    for (std::size_t k = 2; k + 2 < t.size(); ++k)
        EXPECT_NEAR(*cb[k], 0.8 - 1.2 * t[k], 0.3 * kDp / kDt + 1e-3) << k;
}

// Outputs without a crest: the slope is taken over those present when enough are, on both
// sides. For a quadratic x = a + b t + q t^2 the least-squares slope is b + q (2 t_mean +
// mu3 / var) over the points present: exact at t_k when they lie symmetrically about it,
// otherwise the derivative at a time shifted by the set's lopsidedness.
TEST(PostBreakingCelerity, GapsAreBridgedWhenEnoughCrestsRemainOnBothSides) {
    std::vector<double> t;
    std::vector<std::optional<double>> x;
    for (int k = 0; k < 30; ++k) {
        t.push_back(k * kDt);
        x.push_back(0.3 + 0.8 * t.back() - 0.6 * t.back() * t.back());
    }
    for (int k : {10, 12, 14}) x[k].reset();            // 3 gaps near output 12
    for (int k = 20; k <= 24; ++k) x[k].reset();        // 5 in a row
    const auto c = crest_celerity(t, x, 5, 8);
    // k = 12: 8 of 11 present, symmetric about t_12 (gaps at -2, 0, +2): exact.
    ASSERT_TRUE(c[12]);
    EXPECT_NEAR(*c[12], 0.8 - 1.2 * t[12], 1e-9);
    // k = 11 (8 present) and k = 5 (10 present, the gap at 10): lopsided sets. The slope is
    // still the derivative at a time within dt/2 of t_k, so within 1.2 dt / 2 = 0.006 m/s
    // (it is 0.0006 and 0.006 m/s off here; x_c noise of 5 mm costs 0.05 m/s).
    ASSERT_TRUE(c[11]);
    EXPECT_NEAR(*c[11], 0.8 - 1.2 * t[11], 1.2 * kDt / 2 + 1e-9);
    ASSERT_TRUE(c[5]);
    EXPECT_NEAR(*c[5], 0.8 - 1.2 * t[5], 1.2 * kDt / 2 + 1e-9);
    // k = 22: only 6 of 11 present; k = 25: 20-24 missing, 6 present; k = 4: no full
    // window. None of them has a celerity.
    EXPECT_FALSE(c[22]);
    EXPECT_FALSE(c[25]);
    EXPECT_FALSE(c[4]);
    // Enough points but none after t_k: none (k = 19, 5 asked: 15-19 present, 14 and 20-24
    // missing).
    EXPECT_FALSE(crest_celerity(t, x, 5, 5)[19]);
}

TEST(PostBreakingCriterion, FirstCrossingInterpolatedLinearly) {
    using O = std::optional<double>;
    // u - c: -0.9, -0.5, -0.1, +0.3 -> crossing a quarter of the way from output 2 to 3.
    auto x = kinematic_crossing({O(0.1), O(0.5), O(0.9), O(1.3)}, {O(1), O(1), O(1), O(1)});
    ASSERT_TRUE(x);
    EXPECT_EQ(x->k, 3u);
    EXPECT_NEAR(x->f, 0.25, 1e-12);
    // A crest that stands (c = 0) or moves back is not a crossing; no bracket: f = 1.
    x = kinematic_crossing({O(0.1), O(0.2), O(1.2)}, {O(0.0), O(-1), O(1)});
    ASSERT_TRUE(x);
    EXPECT_EQ(x->k, 2u);
    EXPECT_EQ(x->f, 1.0);
    EXPECT_FALSE(kinematic_crossing({O(0.5), O(), O(0.9)}, {O(1), O(1), O()}));
}

TEST(PostBreakingOverhang, DryGapUnderFluidAheadOfTheCrestOnly) {
    Part p = wave_part(0, 0);
    const double xa = 0.5 + 0.5 * kDp;   // ahead of the crest (x = 0.3)
    auto cols = fluid_columns(p, kDp, 0, kLength);
    EXPECT_FALSE(find_overhang(p, cols, kX0, 1.0, 3 * kDp));
    // A lone droplet above the column is not an overhang.
    add(p, xa, eta(xa, kX0) + 5 * kDp, 0.f, ParticleType::Fluid);
    cols = fluid_columns(p, kDp, 0, kLength);
    EXPECT_FALSE(find_overhang(p, cols, kX0, 1.0, 3 * kDp));
    // Two particles together (a tongue) 4 dp above the top: an overhang at that column.
    add(p, xa + 0.3 * kDp, eta(xa, kX0) + 5.5 * kDp, 0.f, ParticleType::Fluid);
    cols = fluid_columns(p, kDp, 0, kLength);
    const auto o = find_overhang(p, cols, kX0, 1.0, 3 * kDp);
    ASSERT_TRUE(o);
    EXPECT_NEAR(*o, xa, 1e-12);
    // Behind the crest it does not count.
    EXPECT_FALSE(find_overhang(p, cols, 0.6, 1.0, 3 * kDp));
}

TEST(PostBreaking, SyntheticWaveBreaksWhereAndWhenTheCrestVelocityReachesTheCelerity) {
    BreakingResult r;
    r.swl = kDepth;
    r.samples = samples_of(30, U_of);
    locate_breaking(r, "synthetic");
    // Errors: the refined crest is within dp/20 (test above), so c is within
    // (dp/20) * 6 / (10 dt) = 0.008 m/s (1 %), and u_c - c is linear in t, so the linear
    // interpolation is exact: t_b is off by dc / (dU/dt) = 0.008 / 6.5 = 1.2e-3 s at most
    // (far less in practice), X_b by c dt_b + dp/20. A wrong bracket would be off by dt.
    EXPECT_NEAR(r.tb, kTStar, 1.3e-3);
    EXPECT_NEAR(r.xb, kX0 + kC * kTStar, kC * 1.3e-3 + kDp / 20);
    EXPECT_NEAR(r.crest_celerity, kC, 0.01);
    EXPECT_NEAR(r.crest_velocity, kC, 0.01);
    EXPECT_NEAR(r.breaker_height, kA, kA * std::pow(kK * kDp / 2, 2));
    EXPECT_FALSE(r.front_vertical_x);
}

TEST(PostBreaking, NoBreakingSaysUpToWhenAndTheLargestRatio) {
    BreakingResult r;
    r.swl = kDepth;
    r.samples = samples_of(12, [](double) { return 0.5 * kC; });
    try {
        locate_breaking(r, "synthetic");
        FAIL() << "expected no breaking";
    } catch (const RunError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("no breaking found"), std::string::npos) << m;
        EXPECT_NE(m.find("t = 0.11 s"), std::string::npos) << m;
        const auto at = m.find("largest u_c/c ");
        ASSERT_NE(at, std::string::npos) << m;
        EXPECT_NEAR(std::stod(m.substr(at + 14)), 0.5, 0.01) << m;
    }
}

// The command on a case folder: case.h5 of a tank (only its configuration is read) and the
// synthetic wave as part files.
namespace {
std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

fs::path make_case(const test::TempDir& d) {
    const fs::path c = d / "case";
    fs::create_directories(c / "out");
    CaseModel m = test::still_tank_2d(kLength, kDepth, kDp, 2);
    // The lattice as gencase makes it: particle x = pointref.x + i dp (here (i + 1/2) dp).
    m.pointref = Vec3(kDp / 2, 0, kDp / 2);
    write_case_file((c / kCaseFileName).string(), m);
    return c;
}

void write_part(const fs::path& c, const Part& p) {
    solver::PartInfo info;
    info.index = p.index;
    info.dim = 2;
    info.case_name = "synthetic";
    solver::write_part_h5(c / "out" / (solver::part_stem(p.index) + ".h5"), p, info);
}
}  // namespace

TEST(PostBreakingCommand, ReportsJsonAndSummaryLine) {
    test::TempDir d;
    const fs::path c = make_case(d);
    write_part(c, wave_part(0, 0, 0, 0.0));   // still water: the first part sets the level
    for (int k = 1; k < 25; ++k) write_part(c, wave_part(k * kDt, U_of(k * kDt), k));
    // The wave enters the region at its start (the crest is first looked for within 4 depths
    // of it, 0.25..0.45 m), as it does from a piston.
    const auto r = test::run_surge("post breaking " + q(c) + " --x-min 0.25 -o " + q(d / "b.json"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("breaking (u_c >= c) at x = "), std::string::npos) << r.output;
    std::ifstream in(d / "b.json");
    const auto j = nlohmann::json::parse(in);
    EXPECT_NEAR(j["still_water_level"].get<double>(), kDepth, 1e-12);
    EXPECT_NEAR(j["tb"].get<double>(), kTStar, 1.3e-3);
    EXPECT_NEAR(j["xb"].get<double>(), kX0 + kC * kTStar, kC * 1.3e-3 + kDp / 20);
    EXPECT_NEAR(j["breaker_depth"].get<double>(), kDepth, 1e-9);
    EXPECT_TRUE(j["front_vertical"].is_null());
    EXPECT_EQ(j["units"]["length"], "m");
    EXPECT_EQ(j["series"]["t"].size(), 25u);
}

TEST(PostBreakingCommand, ClearErrors) {
    test::TempDir d;
    const fs::path c = make_case(d);
    auto r = test::run_surge("post breaking " + q(c));
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("no part files"), std::string::npos) << r.output;
    write_part(c, wave_part(0, 0, 0, 0.0));
    for (int k = 1; k < 12; ++k) write_part(c, wave_part(k * kDt, 0.5 * kC, k));
    r = test::run_surge("post breaking " + q(c) + " --x-max 7");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("--x-max"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("outside the case domain"), std::string::npos) << r.output;
    r = test::run_surge("post breaking " + q(c) + " --x-min 0.5 --x-max 0.5");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("narrower than"), std::string::npos) << r.output;
    r = test::run_surge("post breaking " + q(c) + " --x-min 0.25");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("no breaking found"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("up to t = 0.11 s"), std::string::npos) << r.output;
    const auto at = r.output.find("largest u_c/c ");
    ASSERT_NE(at, std::string::npos) << r.output;
    EXPECT_NEAR(std::stod(r.output.substr(at + 14)), 0.5, 0.01) << r.output;
}
