// `surge post floating` summary from a floating.csv written by the solver's FloatingLog.
#include "test_support.hpp"

#include "surge/core/errors.hpp"
#include "surge/post/floating.hpp"
#include "surge/solver/bodies/floating_record.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

using namespace surge;

namespace {
std::filesystem::path temp_csv(const char* name) {
    return std::filesystem::temp_directory_path() / (std::string("surge_bodies_") + name + ".csv");
}
}  // namespace

TEST(PostFloating, SummaryOfASlidingAndATurningBody) {
    const auto file = temp_csv("summary");
    long long bytes_at_04 = 0;   // the file's length after the row of t = 0.4
    {
        solver::FloatingLog log(file, -1);
        for (int k = 0; k <= 10; ++k) {
            const double t = 0.1 * k;
            solver::FloatingRecord a;  // slides 3 cm along x, speed up to 0.05 m/s
            a.mk = 31;
            a.mkbound = 20;
            a.center = Vec3(2.0 + 0.003 * k, 0, 0.04 - 0.0003 * k);
            a.lin_vel = Vec3(0.05 * (k % 3), 0, 0);
            solver::FloatingRecord b;  // turns 90 deg about y, moves 1 cm
            b.mk = 32;
            b.mkbound = 21;
            b.center = Vec3(1.0 + 0.001 * k, 0, 0.01);
            b.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.05 * M_PI * k, Vec3::UnitY()));
            log.append(t, {a, b});
            if (k == 4) bytes_at_04 = log.bytes();
        }
    }
    const auto s = post::summarize_floating_csv(file, 0.0025, post::kStillMovingSpeed, {{20, "B111"}});
    ASSERT_EQ(s.size(), 2u);
    EXPECT_EQ(s[0].mk, 31);
    EXPECT_EQ(s[0].mkbound, 20);
    EXPECT_EQ(s[0].name, "B111");
    EXPECT_EQ(post::body_label(s[0]), "B111 (mkbound 20)");
    EXPECT_EQ(post::body_label(s[1]), "mkbound 21");
    // a ends at 0.05 (10 % 3) m/s, b at rest: only a still moves (threshold 1 mm/s).
    EXPECT_NEAR(s[0].final_speed, 0.05, 1e-12);
    EXPECT_TRUE(s[0].still_moving);
    EXPECT_FALSE(s[1].still_moving);
    const auto w = post::still_moving_warnings(s, post::kStillMovingSpeed);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find("B111 (mkbound 20) still moves at the last output (t = 1 s): 0.05 m/s > 0.001 m/s"),
              std::string::npos) << w[0];
    // A higher threshold: nothing is moving any more.
    EXPECT_FALSE(post::summarize_floating_csv(file, 0.0025, 0.06)[0].still_moving);
    EXPECT_NEAR(s[0].dx, 0.03, 1e-9);
    EXPECT_NEAR(s[0].distance, std::hypot(0.03, 0.003), 1e-9);
    EXPECT_NEAR(s[0].max_speed, 0.1, 1e-9);
    EXPECT_NEAR(s[0].max_rotation_deg, 0, 1e-6);
    EXPECT_EQ(s[0].mode, "sliding");
    EXPECT_NEAR(s[1].max_rotation_deg, 90, 1e-6);
    EXPECT_EQ(s[1].mode, "rolling/overturned");
    EXPECT_EQ(post::transport_mode(0.001, 1, 0.0025), "none");
    EXPECT_EQ(post::transport_mode(0.002, 1, 0.0025), "sliding");
    // Restart keeps the rows up to the checkpoint only (its recorded length).
    { solver::FloatingLog again(file, bytes_at_04); }
    const auto r = post::summarize_floating_csv(file, 0.0025);
    EXPECT_NEAR(r[0].t1, 0.4, 1e-12);
    std::filesystem::remove(file);
}

TEST(PostFloating, HeadersCarryUnitsPerMetreOfWidthIn2D) {
    const auto file = temp_csv("units");
    for (int dim : {2, 3}) {
        { solver::FloatingLog log(file, -1, dim); }
        std::ifstream in(file);
        std::string header;
        std::getline(in, header);
        const std::string w = dim == 2 ? "/m" : "";
        for (const std::string& col : std::vector<std::string>{"time [s]", "mass [kg" + w + "]", "cx [m]", "vx [m/s]", "wy [rad/s]",
                                      "pitch [deg]", "fluid_fx [N" + w + "]", "fluid_ty [N*m" + w + "]",
                                      "contact_fz [N" + w + "]", "contact_tz [N*m" + w + "]"})
            EXPECT_NE(header.find(col), std::string::npos) << dim << "-D header lacks '" << col << "': " << header;
        if (dim == 2) EXPECT_EQ(header.find("[N]"), std::string::npos) << header;
    }
    std::filesystem::remove(file);
}

TEST(PostFloating, NoBodyRowsOrNoBodiesAreClearErrors) {
    const auto file = temp_csv("empty");
    { solver::FloatingLog log(file, -1, 2); }   // a header and no rows
    try {
        post::summarize_floating_csv(file, 0.001);
        FAIL();
    } catch (const RunError& e) {
        EXPECT_NE(std::string(e.what()).find("surge_bodies_empty.csv: no body rows"), std::string::npos) << e.what();
    }
    std::filesystem::remove(file);
    // A case without casedef/floatings: the tool says so rather than looking for floating.csv.
    test::TempDir dir;
    auto g = test::run_surge("gencase '" + test::example("dambreak2d_small.xml").string() + "' '" +
                             (dir / "c").string() + "' --quiet");
    ASSERT_EQ(g.exit_code, 0) << g.output;
    auto r = test::run_surge("post floating '" + (dir / "c").string() + "'");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("case.h5: the case has no floating bodies (casedef/floatings)"), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "one line: " << r.output;
}

TEST(PostFloating, MissingOrBrokenFileIsAClearError) {
    EXPECT_THROW(post::summarize_floating_csv(temp_csv("missing"), 0.001), RunError);
    const auto file = temp_csv("broken");
    std::ofstream(file) << "time[s],mk\n0,31\n";
    try {
        post::summarize_floating_csv(file, 0.001);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("column mkbound"), std::string::npos) << e.what();
    }
    std::filesystem::remove(file);
}
