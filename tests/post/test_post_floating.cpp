// `surge post floating` summary from a floating.csv written by the solver's FloatingLog.
#include "surge/core/errors.hpp"
#include "surge/post/floating.hpp"
#include "surge/solver/bodies/floating_record.hpp"

#include <gtest/gtest.h>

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
            a.center = Vec3(2.0 + 0.003 * k, 0, 0.04 - 0.0003 * k);
            a.lin_vel = Vec3(0.05 * (k % 3), 0, 0);
            solver::FloatingRecord b;  // turns 90 deg about y, moves 1 cm
            b.mk = 32;
            b.center = Vec3(1.0 + 0.001 * k, 0, 0.01);
            b.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.05 * M_PI * k, Vec3::UnitY()));
            log.append(t, {a, b});
            if (k == 4) bytes_at_04 = log.bytes();
        }
    }
    const auto s = post::summarize_floating_csv(file, 0.0025);
    ASSERT_EQ(s.size(), 2u);
    EXPECT_EQ(s[0].mk, 31);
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

TEST(PostFloating, MissingOrBrokenFileIsAClearError) {
    EXPECT_THROW(post::summarize_floating_csv(temp_csv("missing"), 0.001), RunError);
    const auto file = temp_csv("broken");
    std::ofstream(file) << "time[s],mk\n0,31\n";
    try {
        post::summarize_floating_csv(file, 0.001);
        FAIL();
    } catch (const RunError& e) {
        EXPECT_NE(std::string(e.what()).find("cx"), std::string::npos);
    }
    std::filesystem::remove(file);
}
