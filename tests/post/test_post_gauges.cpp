// `surge post gauges` and the in-run gauges (out/gauges/NAME.csv) on small cases built in
// code: still water of known depth, a dam break whose far end is dry, the same run seen by
// both (issue 4, acceptance 3), restart of the gauge files, and bad input (acceptance 4).
#include "test_cases.hpp"
#include "test_support.hpp"

#include "surge/core/case_file.hpp"
#include "surge/solver/run/part_output.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

using namespace surge;
namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

struct Csv {
    std::vector<std::string> header;
    std::vector<std::vector<std::optional<double>>> rows;   // time first
};

Csv read_csv(const fs::path& p) {
    std::ifstream in(p);
    EXPECT_TRUE(in.good()) << p;
    Csv c;
    std::string line;
    bool first = true;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::string cell;
        std::stringstream ss(line);
        while (std::getline(ss, cell, ',')) cells.push_back(cell);
        if (!line.empty() && line.back() == ',') cells.push_back("");
        if (first) {
            c.header = cells;
            first = false;
            continue;
        }
        std::vector<std::optional<double>> row;
        for (const auto& s : cells)
            row.push_back(s.empty() ? std::nullopt : std::optional<double>(std::stod(s)));
        c.rows.push_back(row);
    }
    return c;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

fs::path make_case(const test::TempDir& d, const std::string& name, const CaseModel& m) {
    const fs::path c = d / name;
    fs::create_directories(c);
    write_case_file((c / kCaseFileName).string(), m);
    return c;
}

// A part file of the model's particles as they are (hydrostatic pressure, given velocity).
void write_part(const fs::path& casedir, int index, double time, const CaseModel& m,
                bool keep_right_half = true) {
    solver::Snapshot s;
    s.time = time;
    const double g = 9.81;
    for (std::size_t i = 0; i < m.particles.size(); ++i) {
        const Vec3 r = m.particles.position(i);
        if (!keep_right_half && m.particles.type[i] == ParticleType::Fluid && r.x() > 0.5) continue;
        s.id.push_back(m.particles.id[i]);
        s.pos.insert(s.pos.end(), {r.x(), r.y(), r.z()});
        s.vel.insert(s.vel.end(), {0.1f, 0.f, 0.f});
        s.rho.push_back(m.particles.rho[i]);
        s.press.push_back(float(1000 * g * std::max(0.0, 0.1 - r.z())));
        s.type.push_back(m.particles.type[i]);
        s.mk.push_back(m.particles.mk[i]);
    }
    solver::PartInfo info;
    info.index = index;
    info.dim = m.dim;
    info.case_name = m.name;
    fs::create_directories(casedir / "out");
    solver::write_part_h5(casedir / "out" / (solver::part_stem(index) + ".h5"), s, info);
}

// Still water 0.1 m deep in a 1 m tank, dp = 0.01 m.
CaseModel still_water() { return test::still_tank_2d(1.0, 0.1, 0.01, 2); }

// Column 0.1 x 0.2 m in a 0.4 x 0.25 m tank (dp 0.01) with three gauges: one in the water
// column, one over the dry far end, a velocity probe in the dry air there.
CaseModel dam_break_with_gauges() {
    CaseModel m = test::dam_break_2d(0.1, 0.4, 0.25, 0.01);
    m.parameters.time_max = 0.04;
    m.parameters.time_out = 0.005;
    Gauge wet;
    wet.kind = "swl";
    wet.name = "wet";
    wet.point0 = Vec3(0.05, 0, 0);
    wet.point2 = Vec3(0.05, 0, 0.24);
    wet.pointdp = 0.005;
    wet.computedt = 0.005;   // = TimeOut: the gauge and the part files see the same steps
    Gauge dry = wet;
    dry.name = "dry";
    dry.point0.x() = dry.point2.x() = 0.37;
    Gauge vel;
    vel.kind = "velocity";
    vel.name = "vel_air";
    vel.point0 = vel.point2 = Vec3(0.37, 0, 0.2);
    vel.computedt = 0.0025;
    Gauge top;   // maxz over the column
    top.kind = "maxz";
    top.name = "top";
    top.point0 = Vec3(0.05, 0, 0);
    top.point2 = Vec3(0.05, 0, 0.3);
    top.distlimit = 0.01;
    top.computedt = 0.005;
    m.gauges = {wet, dry, vel, top};
    return m;
}

}  // namespace

TEST(PostGauges, StillWaterSurfaceAndEmptyWhereDry) {
    test::TempDir d;
    const CaseModel m = still_water();
    const fs::path c = make_case(d, "still", m);
    write_part(c, 0, 0.0, m);
    write_part(c, 1, 0.5, m, /*keep_right_half=*/false);
    const auto r = test::run_surge("post gauges " + q(c) + " --x 0.25 --x 0.75 -o " + q(d / "g.csv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Csv g = read_csv(d / "g.csv");
    ASSERT_EQ(g.header.size(), 3u);
    EXPECT_EQ(g.header[0], "time [s]");
    EXPECT_NE(g.header[1].find("[m]"), std::string::npos);
    ASSERT_EQ(g.rows.size(), 2u);
    EXPECT_DOUBLE_EQ(*g.rows[0][0], 0.0);
    EXPECT_DOUBLE_EQ(*g.rows[1][0], 0.5);
    // The water's real surface is at 0.1 (dp/2 above the top particles); the 0.4 kernel-sum
    // level lies within dp/2 of it.
    ASSERT_TRUE(g.rows[0][1] && g.rows[0][2]);
    EXPECT_NEAR(*g.rows[0][1], 0.1, 0.005);
    EXPECT_NEAR(*g.rows[0][2], 0.1, 0.005);
    EXPECT_NEAR(*g.rows[1][1], *g.rows[0][1], 1e-9);   // the left half did not change
    EXPECT_FALSE(g.rows[1][2].has_value()) << "no water at x = 0.75: the cell must be empty";
}

TEST(PostGauges, PointProbesVelocityPressureAndEmptyInAir) {
    test::TempDir d;
    const CaseModel m = still_water();
    const fs::path c = make_case(d, "still", m);
    write_part(c, 0, 0.0, m);
    test::write_file(d / "pts.txt", "# x y z\n0.5 0 0.05\n\n0.5, 0, 0.2  # above the water\n");
    const auto r = test::run_surge("post gauges " + q(c) + " --vars vel,press --points " +
                                   q(d / "pts.txt") + " -o " + q(d / "p.csv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Csv p = read_csv(d / "p.csv");
    ASSERT_EQ(p.header.size(), 9u);   // time + (vx vy vz press) x 2
    EXPECT_NE(p.header[4].find("[Pa]"), std::string::npos);
    ASSERT_EQ(p.rows.size(), 1u);
    const auto& row = p.rows[0];
    // Shepard interpolation reproduces a constant exactly, and a linear field (hydrostatic
    // pressure) at a point whose neighbours are symmetric about it (the lattice around
    // z = 0.05 is symmetric up to dp/2 offsets): within 1 %.
    EXPECT_NEAR(*row[1], 0.1, 1e-6);
    EXPECT_NEAR(*row[3], 0.0, 1e-9);
    EXPECT_NEAR(*row[4], 1000 * 9.81 * 0.05, 0.01 * 1000 * 9.81 * 0.05);
    for (int k = 5; k < 9; ++k) EXPECT_FALSE(row[k].has_value()) << "probe in the air, column " << k;
}

TEST(PostGauges, BadInputGivesClearErrors) {
    test::TempDir d;
    const CaseModel m = still_water();
    const fs::path c = make_case(d, "still", m);
    // No part files yet.
    auto r = test::run_surge("post gauges " + q(c) + " --x 0.5");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("no part files"), std::string::npos) << r.output;
    write_part(c, 0, 0.0, m);
    // A gauge outside the domain.
    r = test::run_surge("post gauges " + q(c) + " --x 5");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("outside the case domain"), std::string::npos) << r.output;
    // A probe point outside the domain (in z).
    test::write_file(d / "far.txt", "0.5 0 9\n");
    r = test::run_surge("post gauges " + q(c) + " --points " + q(d / "far.txt"));
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("outside the case domain"), std::string::npos) << r.output;
    // An unreadable points file, and a malformed line (named with its number).
    r = test::run_surge("post gauges " + q(c) + " --points " + q(d / "missing.txt"));
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("missing.txt"), std::string::npos) << r.output;
    test::write_file(d / "bad.txt", "0.5 0 0.05\n0.5 zero\n");
    r = test::run_surge("post gauges " + q(c) + " --points " + q(d / "bad.txt"));
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("bad.txt"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("2"), std::string::npos) << r.output;
    // A corrupt (unreadable) part file: named in the error, no partial CSV on stdout.
    test::write_file(c / "out" / "part_0001.h5", "this is not HDF5\n");
    r = test::run_surge("post gauges " + q(c) + " --x 0.5 -o " + q(d / "x.csv"));
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("part_0001.h5"), std::string::npos) << r.output;
    // Not a case folder.
    r = test::run_surge("post gauges " + q(d / "nope") + " --x 0.5");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("no such case folder"), std::string::npos) << r.output;
    // Neither --x nor --points.
    r = test::run_surge("post gauges " + q(c));
    EXPECT_NE(r.exit_code, 0);
}

// The in-run gauges and `surge post gauges` on the same run (acceptance 3), the dry gauge
// at DualSPHysics' no-water values (point0; velocity 0), and the gauge files of a
// stopped-and-restarted run identical to an uninterrupted run's.
TEST(InRunGauges, AgreeWithPostGaugesNoWaterValuesWhenDryAndRestartSafe) {
    test::TempDir d;
    const CaseModel m = dam_break_with_gauges();
    const fs::path c = make_case(d, "dam", m);
    auto r = test::run_surge("run " + q(c) + " --threads 2 --no-vtk");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Csv wet = read_csv(c / "out/gauges/wet.csv");
    const Csv dry = read_csv(c / "out/gauges/dry.csv");
    const Csv vel = read_csv(c / "out/gauges/vel_air.csv");
    ASSERT_EQ(wet.header, (std::vector<std::string>{"time [s]", "swlx [m]", "swly [m]", "swlz [m]"}));
    ASSERT_EQ(vel.header.size(), 4u);
    EXPECT_EQ(vel.header[1], "vx [m/s]");
    ASSERT_GE(wet.rows.size(), 9u);   // t = 0, 0.005, ..., 0.04
    ASSERT_GE(vel.rows.size(), 17u);  // every 0.0025 s
    EXPECT_DOUBLE_EQ(*wet.rows[0][0], 0.0);
    // The column is 0.2 m high at t = 0 and only starts to fall in 0.04 s; the point
    // lies on the gauge's line (x = 0.05, y = 0).
    EXPECT_NEAR(*wet.rows[0][3], 0.2, 0.005);
    for (const auto& row : wet.rows) {
        ASSERT_EQ(row.size(), 4u);
        EXPECT_DOUBLE_EQ(*row[1], 0.05);
        EXPECT_DOUBLE_EQ(*row[2], 0.0);
    }
    // No water on the line: DualSPHysics reports point0 (0.37, 0, 0), and a velocity
    // probe with no fluid around it reports 0 (its sum over no particles).
    for (const auto& row : dry.rows) {
        ASSERT_EQ(row.size(), 4u);
        EXPECT_EQ(*row[1], 0.37) << "t = " << *row[0];
        EXPECT_EQ(*row[2], 0.0);
        EXPECT_EQ(*row[3], 0.0);
    }
    for (const auto& row : vel.rows) {
        ASSERT_EQ(row.size(), 4u);
        for (int k = 1; k < 4; ++k) EXPECT_EQ(*row[k], 0.0);
    }
    // maxz: the highest particle of the column near x = 0.05, half a dp below the surface
    // that the swl gauge finds there (within a dp at every time both sampled).
    const Csv top = read_csv(c / "out/gauges/top.csv");
    ASSERT_EQ(top.header, (std::vector<std::string>{"time [s]", "zmax [m]"}));
    ASSERT_EQ(top.rows.size(), wet.rows.size());
    for (std::size_t i = 0; i < top.rows.size(); ++i) {
        EXPECT_EQ(*top.rows[i][0], *wet.rows[i][0]);
        EXPECT_NEAR(*top.rows[i][1], *wet.rows[i][3], 0.01) << "t = " << *top.rows[i][0];
    }
    // Sampling times: consecutive rows 0.005 s apart up to one step.
    for (std::size_t i = 1; i < wet.rows.size(); ++i)
        EXPECT_NEAR(*wet.rows[i][0] - *wet.rows[i - 1][0], 0.005, 5e-4);

    // Acceptance 3: post gauges from the part files at the same x, within dp/4 at every
    // time both have.
    r = test::run_surge("post gauges " + q(c) + " --x 0.05 --x 0.37 -o " + q(d / "post.csv"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Csv post = read_csv(d / "post.csv");
    std::map<double, std::optional<double>> by_time;
    for (const auto& row : wet.rows) by_time[*row[0]] = row[3];
    int matched = 0;
    for (const auto& row : post.rows) {
        auto it = by_time.find(*row[0]);
        if (it == by_time.end()) continue;
        ++matched;
        ASSERT_TRUE(row[1].has_value());
        EXPECT_NEAR(*row[1], *it->second, 0.01 / 4) << "t = " << *row[0];
        EXPECT_FALSE(row[2].has_value());
    }
    EXPECT_GE(matched, 8);

    // Restart: stop after 0.02 s, continue to 0.04 s: same gauge files byte for byte.
    const fs::path c2 = make_case(d, "dam2", m);
    r = test::run_surge("run " + q(c2) + " --threads 2 --no-vtk --tmax 0.02");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // A row past the checkpoint, as a run killed between a gauge row and its checkpoint
    // leaves: the restart must drop it.
    {
        std::ofstream app(c2 / "out/gauges/wet.csv", std::ios::app);
        app << "0.0225,0.123\n";
    }
    r = test::run_surge("run " + q(c2) + " --threads 2 --no-vtk --restart");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* g : {"wet.csv", "dry.csv", "vel_air.csv"})
        EXPECT_EQ(slurp(c2 / "out/gauges" / g), slurp(c / "out/gauges" / g)) << g;
}

// DualSPHysics runs gauges whose line leaves the domain or starts in a wall: the part
// outside sees no water. A gauge wholly outside runs too, with one warning line naming it.
// A horizontal swl measures the front of the column (x = 0.1 m at t = 0).
TEST(InRunGauges, LinesOutsideTheDomainRunAndHorizontalSwlFindsTheFront) {
    test::TempDir d;
    CaseModel m = dam_break_with_gauges();
    const double dp = 0.01;
    m.gauges[1].point0.x() = m.gauges[1].point2.x() = 7.0;   // "dry": wholly outside
    Gauge below = m.gauges[0];                                 // from under the bed, out of the domain
    below.name = "below";
    below.point0.z() = -0.5;
    Gauge front = m.gauges[0];                                 // horizontal, through the left wall
    front.name = "front";
    front.point0 = Vec3(-0.5, 0, 0.03);
    front.point2 = Vec3(0.39, 0, 0.03);
    Gauge vel_out = m.gauges[2];
    vel_out.name = "vel_out";
    vel_out.point0 = vel_out.point2 = Vec3(0.05, 0, -3.0);
    // masslimit: a higher coefficient puts the level lower (S falls with height); a mass
    // of 0.4 massfluid is the 2-D default itself.
    Gauge coef09 = m.gauges[0];
    coef09.name = "coef09";
    coef09.masslimit_coef = 0.9;
    Gauge kg04 = m.gauges[0];
    kg04.name = "kg04";
    kg04.masslimit = 0.4 * m.constants.massfluid;
    m.gauges.insert(m.gauges.end(), {below, front, vel_out, coef09, kg04});
    const fs::path c = make_case(d, "dam", m);
    const auto r = test::run_surge("run " + q(c) + " --threads 2 --no-vtk");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string log = slurp(c / "out" / "run.log");
    for (const char* name : {"'dry'", "'vel_out'"}) {
        const auto at = log.find(name);
        ASSERT_NE(at, std::string::npos) << log;
        const auto bol = log.rfind('\n', at) + 1, eol = log.find('\n', at);
        const std::string line = log.substr(bol, eol - bol);
        EXPECT_NE(line.find("warning"), std::string::npos) << line;
        EXPECT_NE(line.find("outside the case domain"), std::string::npos) << line;
        EXPECT_EQ(log.find(name, at + 1), std::string::npos) << "one line only:\n" << log;
    }
    // Gauges that are only partly outside are not warned about.
    EXPECT_EQ(log.find("'below'"), std::string::npos) << log;
    EXPECT_EQ(log.find("'front'"), std::string::npos) << log;

    const Csv dry = read_csv(c / "out/gauges/dry.csv");
    ASSERT_GE(dry.rows.size(), 9u);
    for (const auto& row : dry.rows) EXPECT_EQ(*row[1], 7.0);   // point0: no water
    const Csv vel = read_csv(c / "out/gauges/vel_out.csv");
    ASSERT_GE(vel.rows.size(), 17u);
    for (const auto& row : vel.rows)
        for (int k = 1; k < 4; ++k) EXPECT_EQ(*row[k], 0.0);
    // From under the bed: the same surface as the gauge from z = 0 (both interpolate S
    // linearly between samples dp/2 apart; they differ by the sampling offset only).
    const Csv wet = read_csv(c / "out/gauges/wet.csv");
    const Csv bel = read_csv(c / "out/gauges/below.csv");
    ASSERT_EQ(bel.rows.size(), wet.rows.size());
    for (std::size_t i = 0; i < wet.rows.size(); ++i)
        EXPECT_NEAR(*bel.rows[i][3], *wet.rows[i][3], dp / 10) << "t = " << *wet.rows[i][0];
    const Csv c09 = read_csv(c / "out/gauges/coef09.csv");
    const Csv k04 = read_csv(c / "out/gauges/kg04.csv");
    ASSERT_EQ(c09.rows.size(), wet.rows.size());
    ASSERT_EQ(k04.rows.size(), wet.rows.size());
    for (std::size_t i = 0; i < wet.rows.size(); ++i) {
        EXPECT_LT(*c09.rows[i][3], *wet.rows[i][3]) << "t = " << *wet.rows[i][0];
        EXPECT_NEAR(*k04.rows[i][3], *wet.rows[i][3], 1e-9) << "t = " << *wet.rows[i][0];
    }
    std::cout << "level at t = 0: default " << *wet.rows[0][3] << " m, masslimit coef 0.9 "
              << *c09.rows[0][3] << " m\n";
    // The front at t = 0: the column's face plane x = 0.1 plus what the 2-D threshold 0.4
    // adds (0 to h/2, GaugeMath.HorizontalSwlFindsTheSideFaceOfTheWater); later rows never
    // behind it and never ahead of Ritter's dry-bed front 2 sqrt(g H) t (H = 0.2 m).
    const Csv fr = read_csv(c / "out/gauges/front.csv");
    ASSERT_GE(fr.rows.size(), 9u);
    const double h = m.constants.h, x0 = *fr.rows[0][1];
    std::cout << "front at t = 0: x = " << x0 << " m (face 0.1 m, h/2 = " << h / 2 << " m); at t = "
              << *fr.rows.back()[0] << " s: x = " << *fr.rows.back()[1] << " m\n";
    EXPECT_GT(x0, 0.1);
    EXPECT_LT(x0, 0.1 + h / 2);
    for (const auto& row : fr.rows) {
        EXPECT_DOUBLE_EQ(*row[3], 0.03);
        EXPECT_GE(*row[1], x0 - dp / 4) << "t = " << *row[0];
        EXPECT_LE(*row[1], x0 + 2 * std::sqrt(9.81 * 0.2) * *row[0] + dp) << "t = " << *row[0];
    }
}

// Malformed gauges still stop the run before the first step, naming the gauge.
TEST(InRunGauges, MalformedGaugeIsAnErrorBeforeTheRun) {
    test::TempDir d;
    CaseModel m = dam_break_with_gauges();
    m.gauges[1].pointdp = 0;
    const fs::path c = make_case(d, "dam", m);
    const auto r = test::run_surge("run " + q(c) + " --threads 1 --no-vtk");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("'dry'"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("pointdp must be positive"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(c / "out" / "part_0001.h5"));
}

// Issue 17, item 6: a stray out/part_99999999999.h5 broke post gauges, vtk and energy
// with "error: stoi". A number no run writes (more than an int) is not a part file name:
// the tools go on with the others.
TEST(PostGauges, AStrayPartFileWithAHugeNumberIsLeftOut) {
    test::TempDir d;
    const CaseModel m = still_water();
    const fs::path c = make_case(d, "still", m);
    write_part(c, 0, 0.0, m);
    write_part(c, 1, 0.1, m);
    const auto before = test::run_surge("post gauges " + q(c) + " --x 0.5");
    ASSERT_EQ(before.exit_code, 0) << before.output;
    fs::copy_file(c / "out" / "part_0001.h5", c / "out" / "part_99999999999.h5");
    const auto after = test::run_surge("post gauges " + q(c) + " --x 0.5");
    EXPECT_EQ(after.exit_code, 0) << after.output;
    EXPECT_EQ(after.output, before.output);
    for (const char* tool : {"energy", "vtk"}) {
        const auto r = test::run_surge(std::string("post ") + tool + " " + q(c));
        EXPECT_EQ(r.exit_code, 0) << tool << ": " << r.output;
        EXPECT_EQ(r.output.find("stoi"), std::string::npos) << tool << ": " << r.output;
    }
}

// Issue 17, item 7: --dz 1e-9 never finished; --dz 0, -1 and nan silently became the
// default. Each is now an error naming --dz, and a step that would sample a column more
// than a million times is refused at once with the smallest step allowed.
TEST(PostGauges, DzMustBeAPositiveFiniteStepOfAtMostAMillionSamples) {
    test::TempDir d;
    const CaseModel m = still_water();
    const fs::path c = make_case(d, "still", m);
    write_part(c, 0, 0.0, m);
    for (const char* dz : {"0", "-1", "nan", "inf", "1e-9"}) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = test::run_surge("post gauges " + q(c) + " --x 0.5 --dz " + dz, "ulimit -t 60; ");
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        EXPECT_EQ(r.signal, 0) << dz << ": killed after " << s << " s";
        EXPECT_NE(r.exit_code, 0) << dz << ": " << r.output;
        EXPECT_NE(r.output.find("--dz"), std::string::npos) << dz << ": " << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << dz << ": " << r.output;
        EXPECT_LT(s, 20) << dz;
    }
    const auto ok = test::run_surge("post gauges " + q(c) + " --x 0.5 --dz 0.001");
    EXPECT_EQ(ok.exit_code, 0) << ok.output;
}
