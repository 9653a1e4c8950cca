// Issue 5, acceptance 2 to 5 (label `validation`: minutes each on 2 cores).
//  2. examples/floating_box2d.xml (dp 5 mm, box 10 particles across): a box of relative
//     density 0.5 settles to a draft of half its height within 3 % (mean over 1..2 s).
//  3. examples/boulder_slope2d.xml: the boulder on the submerged 1:10 slope moves < dp/10 in 2 s.
//  4. Founding flume, 2-D, dp 2.5 mm (examples/flume2d_coarse.xml): boulder B111 on the slope
//     at x = 2.0 m is carried shoreward (+x) by the solitary wave; 1 and 2 threads give the
//     same floating.csv byte for byte. Needs the piston_solitary wavemaker in the solver.
//  5. 3-D narrow tank dam break (examples/dambreak_block3d_{tall,long}.xml): both runs finish
//     and no body's lowest point goes below the floor (z = 0) by more than distancedp*dp.
//     Run to 0.4 s: the surge reaches the block at 0.2 s and the block is pushed along the
//     floor from then on (10 min per run with 2 threads; the examples' TimeMax 1.0 s lets the
//     block come to rest but costs 2.5 times as much).
#include "floating_run_check.hpp"

#include "surge/post/floating.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace surge;
namespace fs = std::filesystem;

namespace {
std::vector<std::vector<double>> rows(const fs::path& casedir) {
    std::ifstream in(casedir / "out" / "floating.csv");
    std::string line;
    std::getline(in, line);
    std::vector<std::vector<double>> out;
    while (std::getline(in, line)) {
        std::vector<double> v;
        std::stringstream ss(line);
        std::string c;
        while (std::getline(ss, c, ',')) v.push_back(std::stod(c));
        out.push_back(v);
    }
    return out;
}
using test::slurp;
void print_summary(const fs::path& c, const char* what) {
    std::ostringstream os;
    post::write_floating_summary(os, post::summarize_floating(c));
    std::cout << what << ":\n" << os.str();
}
}  // namespace

TEST(FloatingValidation, BoxOfHalfDensitySettlesAtHalfDraft) {
    test::TempDir dir;
    const fs::path c = test::gencase_and_run(dir.path(), "floating_box2d.xml", "--threads 2");
    const double H = 0.05;
    const double d = test::settled_draft(c, H, 0.05, 0.4, 0.2, 1.0);
    RecordProperty("draft_mm", std::to_string(1e3 * d));
    std::cout << "draft " << 1e3 * d << " mm (expected 25), error " << 100 * (d / (H / 2) - 1) << " %\n";
    EXPECT_NEAR(d, H / 2, 0.03 * H / 2);
}

TEST(FloatingValidation, BoulderOnSubmergedSlopeStaysPut) {
    // Kfric 0.6 > tan(5.7 deg) = 0.1: static friction holds the boulder; still water adds
    // no net drag. Its centre must move less than dp/10 in 2 s.
    test::TempDir dir;
    const fs::path c = test::gencase_and_run(dir.path(), "boulder_slope2d.xml", "--threads 2");
    const auto cs = test::floating_centres(c);
    ASSERT_GT(cs.size(), 150u);
    const auto p0 = cs.begin()->second;
    double maxd = 0;
    for (const auto& [t, p] : cs) maxd = std::max(maxd, std::hypot(p.first - p0.first, p.second - p0.second));
    RecordProperty("max_displacement_mm", std::to_string(1e3 * maxd));
    std::cout << "boulder max displacement " << 1e3 * maxd << " mm (limit 0.25 mm)\n";
    EXPECT_LT(maxd, 0.0025 / 10);
}

TEST(FloatingValidation, BoulderB111CarriedShorewardBitIdenticalThreads) {
    test::TempDir dir;
    const fs::path one = dir.path() / "one";
    // To 4 s: the wave reaches x = 2.0 m at ~2 s (the run to TimeMax 6 s costs 1.5 times more).
    const fs::path two = test::gencase_and_run(dir.path(), "flume2d_coarse.xml", "--threads 2 --tmax 4");
    auto g = test::run_surge("gencase '" + test::example("flume2d_coarse.xml").string() + "' '" + one.string() + "'");
    ASSERT_EQ(g.exit_code, 0) << g.output;
    auto r = test::run_surge("run '" + one.string() + "' --no-vtk --threads 1 --tmax 4");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(slurp(one / "out" / "floating.csv"), slurp(two / "out" / "floating.csv"));
    const auto s = post::summarize_floating(two);
    ASSERT_EQ(s.size(), 1u);
    print_summary(two, "B111");
    RecordProperty("b111_dx_m", std::to_string(s[0].dx));
    EXPECT_GT(s[0].dx, 0.0025);  // shoreward by more than one particle spacing
}

TEST(FloatingValidation, DamBreakHitsTallAndLongBlocks) {
    const double dp = 0.005, overlap = 0.5 * dp;
    struct Run {
        const char* xml;
        Eigen::Vector3d half;  // real half sizes
    };
    for (const Run& run : {Run{"dambreak_block3d_tall.xml", {0.01, 0.01, 0.02}},
                           Run{"dambreak_block3d_long.xml", {0.02, 0.01, 0.01}}}) {
        test::TempDir dir;
        const fs::path c = test::gencase_and_run(dir.path(), run.xml, "--threads 2 --tmax 0.4");
        const auto rs = rows(c);
        ASSERT_GT(rs.size(), 40u) << run.xml;
        double lowest = 1e30;
        for (const auto& v : rs) {
            // lowest point of a box: cz - sum_k |R_zk| half_k
            const Eigen::Quaterniond q(v[16], v[17], v[18], v[19]);
            const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
            double reach = 0;
            for (int k = 0; k < 3; ++k) reach += std::fabs(R(2, k)) * run.half[k];
            lowest = std::min(lowest, v[6] - reach);
        }
        print_summary(c, run.xml);
        std::cout << run.xml << ": lowest point " << 1e3 * lowest << " mm (floor 0, limit -"
                  << 1e3 * overlap << " mm)\n";
        EXPECT_GE(lowest, -overlap - 1e-9) << run.xml;
    }
}
