// Three of the DualSPHysics-style case files of issue 16 (tests/gencase/cases/) through gencase
// and a short run, in the default suite:
//  - CaseFlumePrism_Def.xml: a flume drawn the DualSPHysics way, a face-mode drawprism
//    whose polygon is the wet region (bed, a 1:10 beach, a masked lid). Still water,
//    initialised hydrostatically, must stay still and inside: after 0.1 s every fluid
//    particle is still there (none excluded), above the bed and the beach, and the fastest
//    moves at under 0.05 m/s. A wall that let the water through would show the fall's
//    g t = 1 m/s at 0.1 s; the run gives 0.017 m/s (measured), the start-up of a
//    weakly compressible tank.
//  - CaseDambreakMdbc_Def.xml: an mDBC dam break with DualSPHysics' <normals> block. Surge
//    computes the normals from the geometry instead (a note says so), so the run with the
//    block and the run without it are the same run, bit for bit; and the column has
//    collapsed: its front has left the column's 0.3 m by 0.1 s.
//  - CaseBoulderChrono_Def.xml: a concrete boulder (relativeweight 2.015) on the bed of
//    still water, its contacts written as DualSPHysics 5.4 does for Chrono. The body's Kfric
//    and Sfric win over its property's, the restitution comes from the property; the
//    boulder rests: after 0.2 s it has moved less than dp/10 (without contacts it would
//    have fallen g t^2 / 2 = 0.2 m), and the bed carries at least its weight less its full
//    buoyancy, (m - rho0 V) g with V = (5 dp)^2 per metre: water can lift it by no more than
//    the volume it displaces (with no water under it, less; measured: the water carries
//    10.4 N/m of the 24.5 N/m that full buoyancy would, the bed 39.0 N/m of 49.4).
#include "solitary_wave_check.hpp"
#include "surge/core/case_model.hpp"
#include "surge/post/csv_table.hpp"
#include "surge/post/parts.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>

using namespace surge;

namespace {
std::filesystem::path case_xml(const char* name) { return test::source_dir() / "tests/gencase/cases" / name; }
}  // namespace

TEST(DsphStyleCases, FacePrismFlumeHoldsItsStillWater) {
    test::TempDir d;
    const auto c = test::gencase_and_run_file(d.path(), case_xml("CaseFlumePrism_Def.xml"), "--tmax 0.1 --tout 0.1 --threads 2");
    const post::RunFolder run(c);
    ASSERT_EQ(run.part_files().size(), 2u);
    const post::Part last = run.read(1);
    ASSERT_GT(last.time, 0.099);
    std::size_t fluid = 0;
    double lowest = 1e9, fastest = 0;
    for (std::size_t i = 0; i < last.size(); ++i) {
        if (last.type[i] != ParticleType::Fluid) continue;
        ++fluid;
        const double x = last.pos[3 * i], z = last.pos[3 * i + 2];
        const double bed = x < 4 ? 0.0 : 0.1 * (x - 4);
        lowest = std::min(lowest, z - bed);
        EXPECT_GT(x, 0.0);
        fastest = std::max(fastest, std::hypot(double(last.vel[3 * i]), double(last.vel[3 * i + 2])));
    }
    std::cout << "face-prism flume at " << last.time << " s: " << fluid << " fluid particles, lowest "
              << lowest << " m above the bed, fastest " << fastest << " m/s\n";
    EXPECT_EQ(fluid, 2116u);   // tests/gencase/test_gencase_face_prism.cpp
    EXPECT_GT(lowest, 0.0025); // a quarter dp: they start at least half a dp above the face
    EXPECT_LT(fastest, 0.05);
}

TEST(DsphStyleCases, DamBreakWithANormalsBlockRunsAsWithout) {
    const std::string xml = test::read_file(case_xml("CaseDambreakMdbc_Def.xml"));
    const auto a = xml.find("<normals", xml.find("</geometry>")), b = xml.find("</normals>");   // the element, not the comment
    ASSERT_NE(a, std::string::npos);
    ASSERT_NE(b, std::string::npos);
    // Without the block, its lines kept as blank lines so that the rest keeps its line numbers.
    const std::string block = xml.substr(a, b + 10 - a);
    const std::string blank(std::count(block.begin(), block.end(), '\n'), '\n');
    test::TempDir with, without;
    std::ofstream(with.path() / "CaseDambreakMdbc_Def.xml") << xml;
    std::ofstream(without.path() / "CaseDambreakMdbc_Def.xml") << xml.substr(0, a) + blank + xml.substr(b + 10);
    const std::string args = "--tmax 0.1 --tout 0.1 --threads 2";
    const post::RunFolder r1(test::gencase_and_run_file(with.path(), with.path() / "CaseDambreakMdbc_Def.xml", args));
    const post::RunFolder r2(test::gencase_and_run_file(without.path(), without.path() / "CaseDambreakMdbc_Def.xml", args));
    ASSERT_EQ(r1.part_files().size(), 2u);
    ASSERT_EQ(r2.part_files().size(), 2u);
    const post::Part p1 = r1.read(1), p2 = r2.read(1);
    ASSERT_GT(p1.time, 0.099);
    EXPECT_EQ(p1.time, p2.time);
    EXPECT_EQ(p1.id, p2.id);
    EXPECT_EQ(p1.pos, p2.pos);
    EXPECT_EQ(p1.vel, p2.vel);
    EXPECT_EQ(p1.rho, p2.rho);
    double front = 0;
    std::size_t fluid = 0;
    for (std::size_t i = 0; i < p1.size(); ++i)
        if (p1.type[i] == ParticleType::Fluid) front = std::max(front, p1.pos[3 * i]), ++fluid;
    std::cout << "mDBC dam break with <normals>: " << fluid << " fluid particles, front at x = " << front << " m at "
              << p1.time << " s\n";
    EXPECT_GT(front, 0.3 + 0.02);   // beyond the column's 0.3 m by more than dp
}

TEST(DsphStyleCases, ChronoBoulderRestsOnTheBed) {
    test::TempDir d;
    const auto c = test::gencase_and_run_file(d.path(), case_xml("CaseBoulderChrono_Def.xml"), "--threads 2");
    const post::RunFolder run(c);
    ASSERT_EQ(run.config().floatings.size(), 1u);
    const FloatingBody& b = run.config().floatings[0];
    EXPECT_EQ(b.name, "boulder");
    EXPECT_EQ(b.kfric, 0.55);
    EXPECT_EQ(b.sfric, 0.65);
    EXPECT_EQ(b.restitution, 0.2);
    EXPECT_TRUE(run.config().contact.collisions);
    const post::CsvTable t = post::read_csv_table(c / "out/floating.csv");
    ASSERT_GE(t.rows.size(), 4u);
    const auto& first = t.rows.front();
    const auto& last = t.rows.back();
    const std::size_t tc = t.column("time"), cx = t.column("cx"), cz = t.column("cz"), mass = t.column("mass"),
                      ffz = t.column("fluid_fz"), cfz = t.column("contact_fz");
    ASSERT_GT(*last[tc], 0.19);
    const double moved = std::hypot(*last[cx] - *first[cx], *last[cz] - *first[cz]);
    const double weight = *last[mass] * 9.81;
    std::cout << "chrono boulder at " << *last[tc] << " s: moved " << moved << " m; fluid_fz " << *last[ffz]
              << " N/m, contact_fz " << *last[cfz] << " N/m, weight " << weight << " N/m\n";
    EXPECT_LT(moved, 0.001);
    const double buoyancy = 1000 * 9.81 * 0.05 * 0.05;
    EXPECT_GT(*last[cfz], weight - buoyancy);
}

// CaseFloatingImposed_Def.xml (tests/gencase/cases) over 0.1 s, bodies of 7.2 kg/m each:
//  - mk 51, towed: its imposed vx is the list's at each step's start, so by 0.1 s it has
//    moved the list's integral, 0.2 x 0.05 / 2 + 0.1 (t - 0.05), to within the ramp's and the
//    jump's one-step errors (dt ~ 1.5e-4 s: some 3e-5 m; 1e-4 allowed), ends at vx = 0.1,
//    and its imposed pitch rate of 0 keeps it level while z, free, follows the water;
//  - mk 52, pushed by 5 N/m: the fluid only holds it back (no wave from the towed body,
//    0.5 m away at sqrt(g d) = 2 m/s, reaches it by 0.1 s), so vx <= F t / m; and the added
//    mass of a box half in the water, in sway, is well under three times its own, so
//    vx > F t / (4 m) (measured: 0.52 F t / m);
//  - mk 53, left alone in still water, stays nearly still: |vx| < F t / (10 m) (measured
//    0.02 F t / m): the push above is the external force, not the water.
TEST(DsphStyleCases, FloatingBodiesWithImposedVelocityAndExternalForceRun) {
    test::TempDir d;
    const auto c = test::gencase_and_run_file(d.path(), case_xml("CaseFloatingImposed_Def.xml"), "--tmax 0.1 --tout 0.01 --threads 2");
    const post::CsvTable t = post::read_csv_table(c / "out/floating.csv");
    const std::size_t tc = t.column("time"), mkb = t.column("mkbound"), cx = t.column("cx"), vx = t.column("vx"),
                      wy = t.column("wy"), pitch = t.column("pitch"), mass = t.column("mass");
    std::map<int, std::vector<const std::vector<std::optional<double>>*>> by_body;
    for (const auto& r : t.rows) by_body[int(*r[mkb])].push_back(&r);
    ASSERT_EQ(by_body.size(), 3u);
    const auto& towed = by_body[51];
    ASSERT_GE(towed.size(), 10u);
    const auto& first = *towed.front();
    const auto& last = *towed.back();
    const double time = *last[tc];
    ASSERT_GT(time, 0.0999);
    const double along = 0.2 * 0.05 / 2 + 0.1 * (time - 0.05);
    std::cout << "towed body: moved " << *last[cx] - *first[cx] << " m in " << time << " s (list: " << along << ")\n";
    EXPECT_NEAR(*last[cx] - *first[cx], along, 1e-4);
    EXPECT_EQ(*last[vx], 0.1);
    for (const auto* r : towed) {
        EXPECT_EQ(*(*r)[wy], 0.0);
        EXPECT_EQ(std::fabs(*(*r)[pitch]), 0.0);
    }
    const double push = 5 * time / *last[mass];   // F t / m, m/s
    const double pushed = *(*by_body[52].back())[vx], alone = *(*by_body[53].back())[vx];
    std::cout << "pushed body: vx " << pushed << " m/s = " << pushed / push << " F t / m; the one left alone: "
              << alone / push << " F t / m\n";
    EXPECT_LE(pushed, push);
    EXPECT_GT(pushed, push / 4);
    EXPECT_LT(std::fabs(alone), push / 10);
}

// CaseShiftingZones_Def.xml (tests/gencase/cases): a dam break with DualSPHysics' <shifting>
// section, shifted only inside its two zones. Over 0.1 s the run keeps every fluid particle,
// says in its log where it shifts, and differs from the same case shifted everywhere (its
// zones switched off) and from the unshifted one (mode 0): the zones reach the solver.
TEST(DsphStyleCases, ShiftingZonesOfTheSpecialSectionRun) {
    const std::string xml = test::read_file(case_xml("CaseShiftingZones_Def.xml"));
    auto edited = [&](const std::string& from, const std::string& to, bool all) {
        std::string s = xml;
        for (auto at = s.find(from); at != std::string::npos; at = all ? s.find(from, at + to.size()) : std::string::npos)
            s.replace(at, from.size(), to);
        return s;
    };
    test::TempDir zones, everywhere, off;
    std::ofstream(zones.path() / "c_Def.xml") << xml;
    std::ofstream(everywhere.path() / "c_Def.xml") << edited("<shiftingzone>", "<shiftingzone active=\"false\">", true);
    std::ofstream(off.path() / "c_Def.xml") << edited("<mode value=\"3\"", "<mode value=\"0\"", false);
    const std::string args = "--tmax 0.1 --tout 0.1 --threads 2";
    const post::RunFolder a(test::gencase_and_run_file(zones.path(), zones.path() / "c_Def.xml", args));
    const post::RunFolder b(test::gencase_and_run_file(everywhere.path(), everywhere.path() / "c_Def.xml", args));
    const post::RunFolder c(test::gencase_and_run_file(off.path(), off.path() / "c_Def.xml", args));
    EXPECT_NE(test::read_file(a.dir() / "out/run.log").find("Shifting 3 (ShiftCoef -2, ShiftTFS 1.5), in 2 zone(s) only"),
              std::string::npos);
    EXPECT_NE(test::read_file(b.dir() / "out/run.log").find("Shifting 3 (ShiftCoef -2, ShiftTFS 1.5), everywhere"),
              std::string::npos);
    ASSERT_EQ(a.part_files().size(), 2u);
    const post::Part pa = a.read(1), pb = b.read(1), pc = c.read(1), p0 = a.read(0);
    ASSERT_EQ(pa.size(), p0.size());
    std::size_t fluid0 = 0, fluid = 0;
    for (std::size_t i = 0; i < p0.size(); ++i) fluid0 += p0.type[i] == ParticleType::Fluid, fluid += pa.type[i] == ParticleType::Fluid;
    EXPECT_EQ(fluid, fluid0);
    EXPECT_NE(pa.pos, pb.pos);
    EXPECT_NE(pa.pos, pc.pos);
}
