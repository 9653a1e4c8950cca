// tests/gencase/cases/CaseChronoLinks_Def.xml (floating bodies linked as DualSPHysics +
// Chrono link them) in the default suite: gencase and 0.2 s of run. The hinged flap and the
// ball-jointed pendulum keep their joint points where they were (each body's pose from
// out/floating.csv carries the point back onto itself), the pendulum's centre keeps its
// distance from the pivot, and the moored buoy, which no joint holds, moves.
#include "solitary_wave_check.hpp"
#include "surge/core/case_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <fstream>
#include <map>
#include <sstream>

using namespace surge;

namespace {
struct Row {
    double t = 0;
    Vec3 c{0, 0, 0}, w{0, 0, 0};
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
};

// out/floating.csv rows by mkbound (time, mk, mkbound, mass, cx cy cz, vx vy vz, wx wy wz,
// roll pitch yaw, qw qx qy qz, ...).
std::map<int, std::vector<Row>> floating_rows(const std::filesystem::path& csv) {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);   // header
    std::map<int, std::vector<Row>> out;
    while (std::getline(in, line)) {
        std::vector<double> v;
        std::stringstream ss(line);
        for (std::string f; std::getline(ss, f, ',');) v.push_back(std::stod(f));
        if (v.size() < 23) continue;
        Row r;
        r.t = v[0];
        r.c = Vec3(v[4], v[5], v[6]);
        r.w = Vec3(v[10], v[11], v[12]);
        r.q = Eigen::Quaterniond(v[16], v[17], v[18], v[19]).normalized();
        out[int(v[2])].push_back(r);
    }
    return out;
}

// Where a body's pose at `now` (from `first`) carries the point p of its start.
Vec3 carried(const Row& first, const Row& now, const Vec3& p) {
    return now.c + (now.q * first.q.conjugate()).toRotationMatrix() * (p - first.c);
}
}  // namespace

TEST(ChronoLinksCase, JointsKeepTheirPointsInAShortRun) {
    test::TempDir d;
    const auto c = test::gencase_and_run_file(d.path(), test::source_dir() / "tests/gencase/cases/CaseChronoLinks_Def.xml",
                                              "--tmax 0.2 --tout 0.05 --threads 1");
    const auto rows = floating_rows(c / "out/floating.csv");
    ASSERT_EQ(rows.size(), 3u);
    const auto& flap = rows.at(51);
    const auto& buoy = rows.at(52);
    const auto& bob = rows.at(53);
    ASSERT_GE(flap.size(), 4u);
    // The joint points stay put to 1e-6 m: the joints' drift (ODE's constraint compliance is
    // CFM 1e-9) and the 10 digits of floating.csv are far below it, a free body moves
    // centimetres in 0.2 s.
    for (std::size_t i = 1; i < flap.size(); ++i) {
        EXPECT_LE((carried(flap[0], flap[i], Vec3(0.63, 0, 0.03)) - Vec3(0.63, 0, 0.03)).norm(), 1e-6) << flap[i].t;
        EXPECT_LE((carried(bob[0], bob[i], Vec3(0.32, 0, 0.35)) - Vec3(0.32, 0, 0.35)).norm(), 1e-6) << bob[i].t;
    }
    // The bob's centre stays at its distance from the pivot (0.166 m) and swings about it.
    EXPECT_NEAR((bob.back().c - Vec3(0.32, 0, 0.35)).norm(), (bob.front().c - Vec3(0.32, 0, 0.35)).norm(), 1e-6);
    EXPECT_GT((bob.back().c - bob.front().c).norm(), 1e-3);
    // The moored buoy is not held: it moves (the spring pulls it down, its buoyancy up).
    EXPECT_GT((buoy.back().c - buoy.front().c).norm(), 1e-4);
}
