// DualSPHysics case files as users bring them (issue 16): files in tests/gencase/cases/,
// written in the style of DualSPHysics' example families, each using features GenCase
// accepts and Surge once refused: a banner comment before the XML declaration, constants
// given with auto="false", floatings by relativeweight / property / mk lists, <initials>,
// <normals>, lattice 2. Each test generates the particles and checks values that follow
// from the XML; the ones that change the run also run a few steps and read run.log.
#include "surge/core/case_file.hpp"
#include "surge/core/errors.hpp"
#include "surge/core/h5.hpp"
#include "surge/gencase/gencase.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cctype>
#include <regex>
#include <sstream>

namespace {
namespace fs = std::filesystem;
using surge::ParticleType;
using surge::Vec3;

fs::path case_file(const std::string& name) { return surge::test::source_dir() / "tests/gencase/cases" / name; }

// The case file's text with each `from` replaced by `to` (each must occur once).
std::string variant(const std::string& name, const std::vector<std::pair<std::string, std::string>>& edits) {
    std::string s = surge::test::read_file(case_file(name));
    for (const auto& [from, to] : edits) {
        const auto at = s.find(from);
        if (at == std::string::npos || s.find(from, at + 1) != std::string::npos)
            throw std::runtime_error("variant: \"" + from + "\" is not in " + name + " exactly once");
        s.replace(at, from.size(), to);
    }
    return s;
}

surge::CaseModel gen_text(const surge::test::TempDir& d, const std::string& xml, surge::gencase::GenStats* st = nullptr) {
    surge::test::write_file(d / "c_Def.xml", xml);
    fs::copy_file(case_file("Floating_Materials.xml"), d / "Floating_Materials.xml", fs::copy_options::overwrite_existing);
    return surge::gencase::generate_case((d / "c_Def.xml").string(), {}, st);
}

// `surge gencase XML DIR/case --quiet`, then `surge run DIR/case --tmax TMAX --tout TOUT`
// (no VTK, one thread); the case folder.
fs::path gencase_and_run(const surge::test::TempDir& d, const fs::path& xml, const std::string& tmax, const std::string& tout) {
    const fs::path out = d / "case";
    auto r = surge::test::run_surge("gencase '" + xml.string() + "' '" + out.string() + "' --quiet");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    r = surge::test::run_surge("run '" + out.string() + "' --tmax " + tmax + " --tout " + tout + " --no-vtk --threads 1");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return out;
}

// The message gencase refuses the case text with, or "no error".
std::string error_of(const std::string& xml) {
    surge::test::TempDir d;
    try {
        gen_text(d, xml);
    } catch (const surge::InputError& e) {
        return std::string(e.what());
    }
    return std::string("no error");
}

std::size_t count_type(const surge::CaseModel& m, ParticleType t) {
    std::size_t n = 0;
    for (auto k : m.particles.type) n += k == t;
    return n;
}

bool has_note(const surge::gencase::GenStats& st, const std::string& part) {
    for (const auto& n : st.notes)
        if (n.find(part) != std::string::npos) return true;
    return false;
}

// The dt printed on run.log's line of part_NNNN.
double logged_dt(const std::string& log, int part) {
    char tag[32];
    std::snprintf(tag, sizeof tag, "[part_%04d]", part);
    const auto at = log.find(tag);
    if (at == std::string::npos) return -1;
    std::smatch mt;
    const std::string line = log.substr(at, log.find('\n', at) - at);
    if (!std::regex_search(line, mt, std::regex("dt ([0-9.e+-]+) s"))) return -1;
    return std::stod(mt[1]);
}

// CaseDambreakGiven_Def.xml: 0.3 m x 0.3 m of water at dp 0.02 in a 1 m tank; the tank's
// walls take the column's first row and column: 15 x 15 fluid particles. The walls: 3
// layers (2h <= 3 dp with h = sqrt(2) dp), the bed 55 points wide, the sides 30 high.
constexpr std::size_t kFluid = 225, kBound = 3 * 55 + 2 * 3 * 30;
}  // namespace

TEST(GencaseDsphCompat, CommentBeforeXmlDeclarationIsAccepted) {
    surge::test::TempDir d;
    surge::gencase::GenStats st;
    const auto m = surge::gencase::generate_case(case_file("CaseDambreakGiven_Def.xml").string(), {}, &st);
    EXPECT_EQ(count_type(m, ParticleType::Fluid), kFluid);
    EXPECT_EQ(count_type(m, ParticleType::Fixed), kBound);
    // Line numbers stay those of the file: an unknown element on line 26 is named there.
    const std::string bad = variant("CaseDambreakGiven_Def.xml", {{"<mkconfig boundcount=\"240\" fluidcount=\"9\" />",
                                                                    "<mkconfig boundcount=\"240\" fluidcount=\"9\" /><bogus />"}});
    surge::test::write_file(d / "bad_Def.xml", bad);
    try {
        surge::gencase::generate_case((d / "bad_Def.xml").string(), {});
        FAIL() << "an unknown element was accepted";
    } catch (const surge::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("bad_Def.xml:24: <bogus>"), std::string::npos) << e.what();
    }
    // A declaration after an element is still malformed XML.
    surge::test::write_file(d / "late_Def.xml", "<!-- a -->\n<case/>\n<?xml version=\"1.0\" ?>\n");
    EXPECT_THROW(surge::gencase::generate_case((d / "late_Def.xml").string(), {}), surge::InputError);
}

TEST(GencaseDsphCompat, GivenSpeedOfSoundIsUsedByTheRun) {
    surge::test::TempDir d;
    const fs::path out = d / "case";
    auto r = surge::test::run_surge("gencase '" + case_file("CaseDambreakGiven_Def.xml").string() + "' '" + out.string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("note: constantsdef speedsound 50 m/s given (auto=\"false\")"), std::string::npos) << r.output;
    const surge::CaseModel m = surge::read_case_file((out / "case.h5").string());
    EXPECT_DOUBLE_EQ(m.constants.cs0, 50.0);
    EXPECT_NEAR(m.constants.b, 50.0 * 50.0 * 1000 / 7, 1e-6);
    r = surge::test::run_surge("run '" + out.string() + "' --tmax 0.003 --tout 0.001 --no-vtk --threads 1");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string log = surge::test::read_file(out / "out/run.log");
    EXPECT_NE(log.find("c0 50 m/s"), std::string::npos) << log;
    // Symplectic dt = CFL h / (c0 + viscous term): at t ~ 1 ms the water moves at ~ g t =
    // 0.01 m/s, so dt is CFL h/c0 = 1.131e-4 s within 2 %; the computed c0 (20 sqrt(g 0.28)
    // = 33.1 m/s) would give 1.71e-4 s.
    const double expect = 0.2 * m.constants.h / 50.0;
    EXPECT_NEAR(logged_dt(log, 1), expect, 0.02 * expect) << log;
}

TEST(GencaseDsphCompat, ConstantsGivenWithAutoFalse) {
    const std::string f = "CaseDambreakGiven_Def.xml";
    const std::string ss_given = "<speedsound value=\"50\" auto=\"false\"";
    const std::string ss_auto = "<speedsound value=\"50\" auto=\"true\"";
    {   // auto="true" keeps the computed value: 20 sqrt(9.81 * 0.28), hswl the fluid's height.
        surge::test::TempDir d;
        const auto m = gen_text(d, variant(f, {{ss_given, ss_auto}}));
        EXPECT_NEAR(m.constants.hswl, 0.28, 1e-12);
        EXPECT_NEAR(m.constants.cs0, 20 * std::sqrt(9.81 * 0.28), 1e-9);
    }
    {   // hswl given: c0 = coefsound sqrt(g hswl).
        surge::test::TempDir d;
        surge::gencase::GenStats st;
        const auto m = gen_text(d, variant(f, {{ss_given, ss_auto}, {"<hswl value=\"0\" auto=\"true\"", "<hswl value=\"0.5\" auto=\"false\""}}), &st);
        EXPECT_DOUBLE_EQ(m.constants.hswl, 0.5);
        EXPECT_NEAR(m.constants.cs0, 20 * std::sqrt(9.81 * 0.5), 1e-9);
        EXPECT_TRUE(has_note(st, "hswl 0.5 m given")) << (st.notes.empty() ? "" : st.notes[0]);
    }
    {   // speedsystem given: c0 = coefsound speedsystem.
        surge::test::TempDir d;
        const auto m = gen_text(d, variant(f, {{ss_given, ss_auto}, {"<speedsystem value=\"0\" auto=\"true\"", "<speedsystem value=\"2\" auto=\"false\""}}));
        EXPECT_NEAR(m.constants.cs0, 40, 1e-12);
    }
    {   // b given: B used, c0 = sqrt(gamma B / rho0) (DualSPHysics' solver), even with speedsound given.
        surge::test::TempDir d;
        surge::gencase::GenStats st;
        const auto m = gen_text(d, variant(f, {{"<b value=\"0\" auto=\"true\"", "<b value=\"1e5\" auto=\"false\""}}), &st);
        EXPECT_DOUBLE_EQ(m.constants.b, 1e5);
        EXPECT_NEAR(m.constants.cs0, std::sqrt(7 * 1e5 / 1000), 1e-9);
        EXPECT_TRUE(has_note(st, "speedsound 50 m/s given (auto=\"false\"): not used: b is given"));
        // The hydrostatic start uses that B: the bottom fluid row (z = 0.02, 0.28 m under the top).
        float rho_bottom = 0;
        for (std::size_t i = 0; i < m.particles.size(); ++i)
            if (m.particles.type[i] == ParticleType::Fluid && std::abs(m.particles.pos[3 * i + 2] - 0.02) < 1e-9)
                rho_bottom = m.particles.rho[i];
        EXPECT_NEAR(rho_bottom, 1000 * std::pow(1 + 1000 * 9.81 * 0.28 / 1e5, 1 / 7.0), 1e-3);
    }
    {   // h given: used, and it sets the default wall layers (2h = 0.09 m <= 5 dp).
        surge::test::TempDir d;
        const auto m = gen_text(d, variant(f, {{"<h value=\"0\" auto=\"true\"", "<h value=\"0.045\" auto=\"false\""}}));
        EXPECT_DOUBLE_EQ(m.constants.h, 0.045);
        EXPECT_EQ(count_type(m, ParticleType::Fixed), 5u * 59 + 2 * 5 * 30);  // bed x -0.08..1.08
    }
    {   // masses given.
        surge::test::TempDir d;
        const auto m = gen_text(d, variant(f, {{"<massfluid value=\"0\" auto=\"true\"", "<massfluid value=\"0.5\" auto=\"false\""},
                                               {"<massbound value=\"0\" auto=\"true\"", "<massbound value=\"0.25\" auto=\"false\""}}));
        for (std::size_t i = 0; i < m.particles.size(); ++i)
            ASSERT_FLOAT_EQ(m.particles.mass[i], m.particles.type[i] == ParticleType::Fluid ? 0.5f : 0.25f);
    }
    {   // A given value must be positive: one line naming the element.
        surge::test::TempDir d;
        try {
            gen_text(d, variant(f, {{"<b value=\"0\" auto=\"true\"", "<b value=\"0\" auto=\"false\""}}));
            FAIL() << "b = 0 given was accepted";
        } catch (const surge::InputError& e) {
            EXPECT_NE(std::string(e.what()).find("<b>: b given with auto=\"false\" must be positive"), std::string::npos) << e.what();
        }
    }
}

// CaseFloatingBoxes_Def.xml: four 0.1 m boxes (6 x 6 particles at dp 0.02), mks 51-53 in
// one <floating> with relativeweight 0.5, mk 54 alone with 1.2 and "pvc+SetKfric".
TEST(GencaseDsphCompat, FloatingListsRelativeWeightAndProperties) {
    surge::gencase::GenStats st;
    const auto m = surge::gencase::generate_case(case_file("CaseFloatingBoxes_Def.xml").string(), {}, &st);
    ASSERT_EQ(m.floatings.size(), 4u);
    const double dp2 = 0.02 * 0.02;
    for (int k = 0; k < 4; ++k) {
        const auto& b = m.floatings[k];
        EXPECT_EQ(b.mkbound, 51 + k);
        EXPECT_EQ(b.particle_count, 36u);
        const double rw = k < 3 ? 0.5 : 1.2;
        EXPECT_DOUBLE_EQ(b.rhopbody, rw * 1000);
        EXPECT_NEAR(b.mass, rw * 1000 * 36 * dp2, 1e-9);
        // pvc from the property file; SetKfric's Kfric_User replaces its Kfric for mk 54.
        EXPECT_DOUBLE_EQ(b.kfric, k < 3 ? 0.45 : 0.1234);
        EXPECT_DOUBLE_EQ(b.restitution, 0.6);
    }
    EXPECT_EQ(count_type(m, ParticleType::Floating), 4u * 36);
    ASSERT_EQ(m.contact.materials.size(), 1u);   // the tank, linked to steel
    EXPECT_EQ(m.contact.materials[0].mkbound, 0);
    EXPECT_DOUBLE_EQ(m.contact.materials[0].kfric, 0.35);
    EXPECT_DOUBLE_EQ(m.contact.materials[0].restitution, 0.7);
    EXPECT_TRUE(has_note(st, "property \"pvc\": Young_Modulus 3e+09 Pa and PoissonRatio 0.3 read, not used"));
    EXPECT_TRUE(has_note(st, "property \"steel\": Young_Modulus 2.1e+11 Pa"));

    const std::string f = "CaseFloatingBoxes_Def.xml";
    const std::string list = "<floating mkbound=\"51-53\" relativeweight=\"0.5\"";
    {   // A range far beyond what is drawn: the mks with particles become bodies.
        surge::test::TempDir d;
        const auto m2 = gen_text(d, variant(f, {{list, "<floating mkbound=\"1-40,51, 52-53,55-1000\" relativeweight=\"0.5\""}}));
        ASSERT_EQ(m2.floatings.size(), 4u);
        EXPECT_EQ(m2.floatings[2].mkbound, 53);
        EXPECT_EQ(count_type(m2, ParticleType::Fixed), count_type(m, ParticleType::Fixed));
    }
    {   // massbody with a list: each body gets it.
        surge::test::TempDir d;
        const auto m2 = gen_text(d, variant(f, {{list + " property=\"pvc\" comment=\"Three light boxes\" />",
                                                 "<floating mkbound=\"51-53\"><massbody value=\"3\" /></floating>"}}));
        for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(m2.floatings[k].mass, 3.0);
    }
    EXPECT_NE(error_of(variant(f, {{list, "<floating mkbound=\"60-70\" relativeweight=\"0.5\""}})).find(
                  "<floating>: none of the mks of mkbound=\"60-70\" has particles"), std::string::npos);
    EXPECT_NE(error_of(variant(f, {{list, "<floating mkbound=\"53-51\" relativeweight=\"0.5\""}})).find(
                  "cannot read mk list \"53-51\": range 53-51 goes down"), std::string::npos);
    EXPECT_NE(error_of(variant(f, {{list, "<floating mkbound=\"51-5x\" relativeweight=\"0.5\""}})).find(
                  "\"5x\" is not an mk"), std::string::npos);
    EXPECT_NE(error_of(variant(f, {{list, "<floating mkbound=\"51-53\" relativeweight=\"0.5\" rhopbody=\"800\""}})).find(
                  "give rhopbody or relativeweight, not both"), std::string::npos);
    EXPECT_NE(error_of(variant(f, {{list + " property=\"pvc\" comment=\"Three light boxes\" />",
                                    "<floating mkbound=\"51-53\" rhopbody=\"500\"><center x=\"0\" y=\"0\" z=\"0\" /></floating>"}}))
                  .find("<center> and <inertia> describe one body"), std::string::npos);
    EXPECT_NE(error_of(variant(f, {{"<floating mkbound=\"54\"", "<floating mkbound=\"53\""}})).find(
                  "mkbound 53 is already a floating"), std::string::npos);
}

TEST(GencaseDsphCompat, FloatingBodiesOfAListRunWithTheirMasses) {
    surge::test::TempDir d;
    const fs::path out = gencase_and_run(d, case_file("CaseFloatingBoxes_Def.xml"), "0.002", "0.001");
    EXPECT_EQ(surge::test::read_file(out / "out/run.log").find("motions about an axis"), std::string::npos);   // none here
    // floating.csv: time, mk, mkbound, mass, ... one row per body and output.
    const std::string csv = surge::test::read_file(out / "out/floating.csv");
    for (const char* row : {"\n0,62,51,7.2,", "\n0,63,52,7.2,", "\n0,64,53,7.2,", "\n0,65,54,17.28,"})
        EXPECT_NE(csv.find(row), std::string::npos) << row << " in\n" << csv.substr(0, 600);
}

// CaseFloatingImposed_Def.xml: GenCase's template's time lists of a floating body
// (linearvel, angularvel: <vel>; linearforce from a data file; angularforce: <force>), with
// absent and "none" components, a jump at a repeated time, and what a user gets wrong.
TEST(GencaseDsphCompat, FloatingImposedVelocitiesAndExternalForces) {
    const auto m = surge::gencase::generate_case(case_file("CaseFloatingImposed_Def.xml").string(), {}, nullptr);
    ASSERT_EQ(m.floatings.size(), 3u);
    const auto& towed = m.floatings[0];
    EXPECT_EQ(towed.mkbound, 51);
    EXPECT_EQ(towed.linearvel.time, (std::vector<double>{0, 0.05, 0.05}));
    EXPECT_EQ(towed.linearvel.value[1].x(), 0.2);
    EXPECT_EQ(towed.linearvel.value[2].x(), 0.1);
    EXPECT_TRUE(std::isnan(towed.linearvel.value[0].y()));   // absent: free
    EXPECT_TRUE(std::isnan(towed.linearvel.value[0].z()));   // "none": free
    EXPECT_TRUE(std::isnan(towed.linearvel.value[2].z()));
    ASSERT_EQ(towed.angularvel.value.size(), 1u);
    EXPECT_EQ(towed.angularvel.value[0].y(), 0.0);
    EXPECT_TRUE(std::isnan(towed.angularvel.value[0].x()));
    EXPECT_TRUE(towed.linearforce.empty());
    const auto& pushed = m.floatings[1];
    EXPECT_EQ(pushed.linearforce.time, (std::vector<double>{0, 10}));   // the data file's rows
    EXPECT_EQ(pushed.linearforce.value[1], Vec3(5, 0, 0));
    EXPECT_EQ(pushed.angularforce.value.at(0), Vec3(0, 0, 0));
    EXPECT_TRUE(pushed.linearvel.empty());
    EXPECT_TRUE(m.floatings[2].linearvel.empty() && m.floatings[2].linearforce.empty());

    const std::string f = "CaseFloatingImposed_Def.xml";
    const std::string jump = "<vel time=\"0.05\" x=\"0.1\" />";
    auto with_data = [&](const std::string& xml, const std::string& csv) {
        surge::test::TempDir d;
        surge::test::write_file(d / "CaseFloatingImposed_force.csv", csv);
        try {
            gen_text(d, xml);
        } catch (const surge::InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string csv = surge::test::read_file(case_file("CaseFloatingImposed_force.csv"));
    EXPECT_NE(with_data(variant(f, {{jump, "<vel time=\"0.04\" x=\"0.1\" />"}}), csv)
                  .find(":57: <vel>: time 0.04 is before the previous row's (times must not decrease)"), std::string::npos);
    EXPECT_NE(with_data(variant(f, {{jump, "<vel time=\"0.05\" x=\"fast\" />"}}), csv).find(":57: <vel>:"),
              std::string::npos);
    EXPECT_NE(with_data(variant(f, {{"<angularforce>", "<angularforce file=\"x.csv\">"}}), csv)
                  .find("<angularforce>: give file=\"...\" or <force> rows, not both"), std::string::npos);
    EXPECT_NE(with_data(variant(f, {{"<vel time=\"0\" x=\"none\" y=\"0\" z=\"none\" />", ""}}), csv)
                  .find("<angularvel>: no <vel time="), std::string::npos);
    EXPECT_NE(error_of(surge::test::read_file(case_file(f))).find("<linearforce>: cannot open file=\"CaseFloatingImposed_force.csv\""),
              std::string::npos);
    EXPECT_NE(with_data(surge::test::read_file(case_file(f)), "# t fx fy fz\n0;5;0;0\n1;5;0\n")
                  .find("CaseFloatingImposed_force.csv:3: <linearforce data file>: a row of 3 values, expected \"time x y z\""),
              std::string::npos);
    EXPECT_NE(with_data(surge::test::read_file(case_file(f)), "time;fx;fy;fz\n0;5;0;0\n1;5;0;0\n")
                  .find("CaseFloatingImposed_force.csv:1: <linearforce data file>: column 0 is 'time', expected a finite number"),
              std::string::npos);
    EXPECT_NE(with_data(surge::test::read_file(case_file(f)), "0;5;0;0\n").find("fewer than two rows"), std::string::npos);
}

// CaseInitials_Def.xml: mkfluid 0 fills x 0.02..1.0 (50 x 20 particles at dp 0.02, the
// tank taking x = 0 and z = 0), mkfluid 1 x 1.02..1.98 (49 x 20); velocity2 gives mk 0
// vx = z / 0.4; mk 1 gets vx = 0.5 where x >= 1.5 (25 columns), then a random jitter of up
// to 2 mm in x and z.
TEST(GencaseDsphCompat, InitialsVelocityProfilesAndMoveRandom) {
    surge::gencase::GenStats st;
    const auto m = surge::gencase::generate_case(case_file("CaseInitials_Def.xml").string(), {}, &st);
    const auto& p = m.particles;
    std::size_t n0 = 0, n1 = 0, fast = 0;
    double sx = 0, sz = 0, sxx = 0, szz = 0, dmax = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.type[i] != ParticleType::Fluid) continue;
        const double x = p.pos[3 * i], z = p.pos[3 * i + 2];
        if (p.mk[i] == 1) {  // mkfluid 0: on the lattice, vx = z/0.4 exactly (float)
            ++n0;
            EXPECT_NEAR(std::remainder(x, 0.02), 0, 1e-9);
            ASSERT_NEAR(p.vel[3 * i], z / 0.4, 1e-6) << "z " << z;
            ASSERT_EQ(p.vel[3 * i + 2], 0.f);
        } else {
            ++n1;
            // Displacements from the nearest lattice point, within +-2 mm (dp/10).
            const double dx = std::remainder(x, 0.02), dz = std::remainder(z, 0.02);
            dmax = std::max({dmax, std::abs(dx), std::abs(dz)});
            sx += dx, sz += dz, sxx += dx * dx, szz += dz * dz;
            EXPECT_EQ(p.pos[3 * i + 1], 0.0);  // 2-D: y stays
            if (p.vel[3 * i] == 0.5f) ++fast;
            else ASSERT_EQ(p.vel[3 * i], 0.f);
        }
    }
    EXPECT_EQ(n0, 50u * 20);
    EXPECT_EQ(n1, 49u * 20);
    EXPECT_EQ(fast, 25u * 20);  // x = 1.50 .. 1.98 before the jitter (onlypos sees the lattice)
    EXPECT_LE(dmax, 0.002 + 1e-12);
    // Uniform on [-d, d]: mean 0 (3 sigma/sqrt(n) = 1.1e-4 m for n = 980), standard
    // deviation d/sqrt(3) = 1.155 mm (its sampling error is 1.4 %; 10 % is 7 of those).
    const double sd = 0.002 / std::sqrt(3.0), n = static_cast<double>(n1);
    EXPECT_NEAR(sx / n, 0, 3 * sd / std::sqrt(n));
    EXPECT_NEAR(sz / n, 0, 3 * sd / std::sqrt(n));
    EXPECT_NEAR(std::sqrt(sxx / n), sd, 0.1 * sd);
    EXPECT_NEAR(std::sqrt(szz / n), sd, 0.1 * sd);
    EXPECT_TRUE(has_note(st, "initials <moverandom> (line 47): moved at random by up to (0.002, 0, 0.002) m for 980 particles"));
    EXPECT_TRUE(has_note(st, "initials <velocity> (line 41): initial velocity set for 500 particles"));
    // The same seed gives the same particles.
    const auto again = surge::gencase::generate_case(case_file("CaseInitials_Def.xml").string(), {});
    EXPECT_EQ(again.particles.pos, p.pos);

    const std::string f = "CaseInitials_Def.xml";
    EXPECT_NE(error_of(variant(f, {{"<moverandom mkfluid=\"1\"", "<densitymesh mkfluid=\"1\" /><moverandom mkfluid=\"1\""}}))
                  .find("<densitymesh>: not supported: Surge applies <velocity>, <moverandom>, <move> (fluid), <densityuniform>, "
                        "<densitygradient> and <densitydepth>"), std::string::npos);
    EXPECT_NE(error_of(variant(f, {{"<posmin x=\"1.5\" />", "<posmin x=\"5\" />"}})).find("<velocity>: selects no particle"),
              std::string::npos);
    EXPECT_NE(error_of(variant(f, {{"v2=\"1\" z=\"0\" z2=\"0.4\"", "v2=\"1\" z=\"0.4\" z2=\"0.4\""}})).find("z and z2 must differ"),
              std::string::npos);
}

// execution/special/initialize (DualSPHysics' _FmtXML_Initialize): <fluidvelocity> has the
// format of initials' <velocity> and is applied after them (DualSPHysics applies it as the
// run starts), so on mkfluid 0 below x = 0.5 its uniform 0.25 m/s replaces the initials'
// linear profile vx = z / 0.4; a <boundnormal_set> gets a note (Surge computes the normals).
TEST(GencaseDsphCompat, InitializeFluidVelocityAfterTheInitialsAndNormalsNoted) {
    surge::test::TempDir d;
    surge::gencase::GenStats st;
    const std::string section =
        "<special><initialize>"
        "<fluidvelocity mkfluid=\"0\"><direction x=\"1\" y=\"0\" z=\"0\" /><velocity v=\"0.25\" />"
        "<onlypos><posmax x=\"0.5\" y=\"1\" z=\"1\" /></onlypos></fluidvelocity>"
        "<fluidvelocity mkfluid=\"1\" active=\"false\"><velocity v=\"9\" /></fluidvelocity>"
        "<boundnormal_set mkbound=\"0\"><normal x=\"0\" y=\"0\" z=\"1\" /></boundnormal_set>"
        "</initialize></special>\n        <parameters>";
    const auto m = gen_text(d, variant("CaseInitials_Def.xml", {{"<parameters>", section}}), &st);
    const auto& p = m.particles;
    std::size_t set = 0, profile = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.type[i] != ParticleType::Fluid || p.mk[i] != 1) continue;   // mkfluid 0
        const double x = p.pos[3 * i], z = p.pos[3 * i + 2];
        if (x <= 0.5) {
            ++set;
            ASSERT_EQ(p.vel[3 * i], 0.25f) << "x " << x << " z " << z;
        } else {
            ++profile;
            ASSERT_NEAR(p.vel[3 * i], z / 0.4, 1e-6) << "x " << x << " z " << z;
        }
    }
    EXPECT_EQ(set, 25u * 20);       // x = 0.02 .. 0.50
    EXPECT_EQ(profile, 25u * 20);   // x = 0.52 .. 1.00
    EXPECT_TRUE(has_note(st, "initialize <boundnormal_set mkbound=\"0\"> (line "));
    EXPECT_TRUE(has_note(st, "not applied: Surge computes every boundary particle's normal from the drawn solids"));
    EXPECT_NE(error_of(variant("CaseInitials_Def.xml",
                               {{"<parameters>", "<special><initialize><fluidvelocity mkbound=\"0\"><velocity v=\"1\" />"
                                                 "</fluidvelocity></initialize></special><parameters>"}}))
                  .find("<fluidvelocity>: applies to fluid only (mkfluid)"), std::string::npos);
    EXPECT_NE(error_of(variant("CaseInitials_Def.xml",
                               {{"<parameters>", "<special><initialize><fluidpressure mkfluid=\"0\" /></initialize></special><parameters>"}}))
                  .find("<fluidpressure>"), std::string::npos);
}

// CaseShiftingZones_Def.xml: DualSPHysics' <shifting> section (mode 3, coefficient,
// fsthreshold, two zones). The section wins over the parameter Shifting 0 (a note); a zone
// by size is that box; one by vecx/vecy/vecz turned by -45 degrees about point1 -> point2 =
// +y is turned as DualSPHysics' MatrixRot turns it: by +45 degrees about +y (right-hand
// rule), so vecx (0.3, 0, 0) becomes 0.3 (cos 45, 0, -sin 45) and vecz 0.3 (sin 45, 0, cos 45).
TEST(GencaseDsphCompat, ShiftingSectionAndItsZones) {
    surge::gencase::GenStats st;
    const auto m = surge::gencase::generate_case(case_file("CaseShiftingZones_Def.xml").string(), {}, &st);
    const auto& p = m.parameters;
    EXPECT_EQ(p.shifting, 3);
    EXPECT_EQ(p.shift_coef, -2.0);
    EXPECT_EQ(p.shift_tfs, 1.5);
    ASSERT_EQ(p.shifting_zones.size(), 2u);
    const auto& a = p.shifting_zones[0];
    EXPECT_EQ(a.origin, Vec3(0, 0, 0));
    EXPECT_EQ(a.ex, Vec3(0.15, 0, 0));
    EXPECT_EQ(a.ez, Vec3(0, 0, 0.8));
    const auto& b = p.shifting_zones[1];
    const double c = 0.3 * std::sqrt(0.5);
    EXPECT_NEAR((b.origin - Vec3(0.6, -0.5, 0)).norm(), 0, 1e-12);
    EXPECT_NEAR((b.ex - Vec3(c, 0, -c)).norm(), 0, 1e-12);
    EXPECT_NEAR((b.ey - Vec3(0, 1, 0)).norm(), 0, 1e-12);
    EXPECT_NEAR((b.ez - Vec3(c, 0, c)).norm(), 0, 1e-12);
    EXPECT_TRUE(has_note(st, "special <shifting> (line 54): mode 3 replaces the parameter Shifting 0"));

    const std::string f = "CaseShiftingZones_Def.xml";
    {   // mode 0: off, the rest not read (as DualSPHysics), the zones too.
        surge::test::TempDir d;
        const auto m0 = gen_text(d, variant(f, {{"<mode value=\"3\"", "<mode value=\"0\""}}));
        EXPECT_EQ(m0.parameters.shifting, 0);
        EXPECT_TRUE(m0.parameters.shifting_zones.empty());
    }
    {   // without coefficient and fsthreshold: the section's defaults, -2 and 0, with a note
        // for the parameter they replace.
        surge::test::TempDir d;
        surge::gencase::GenStats st1;
        const auto m1 = gen_text(d, variant(f, {{"<fsthreshold value=\"1.5\" comment=\"Threshold to detect free surface (2-D: 1.5)\" />", ""},
                                                {"<parameter key=\"Shifting\" value=\"0\" />",
                                                 "<parameter key=\"ShiftTFS\" value=\"1.2\" />"}}), &st1);
        EXPECT_EQ(m1.parameters.shift_tfs, 0.0);
        EXPECT_TRUE(has_note(st1, "special <shifting> (line 54): fsthreshold 0 replaces the parameter ShiftTFS (line "));
    }
    // Shifting switched on twice, by the parameter and by the section: refused, as DualSPHysics does.
    EXPECT_NE(error_of(variant(f, {{"<parameter key=\"Shifting\" value=\"0\" />", "<parameter key=\"Shifting\" value=\"2\" />"}}))
                  .find(":54: <shifting>: shifting is defined twice, by the parameter Shifting 2 (line "), std::string::npos);
    EXPECT_NE(error_of(variant(f, {{"<mode value=\"3\"", "<mode value=\"4\""}}))
                  .find(":55: <mode>: mode value=\"4\" (expected 0 none, 1 ignore boundary, 2 ignore fixed or 3 full)"),
              std::string::npos);
    EXPECT_NE(error_of(variant(f, {{"anglesunits=\"degrees\"", "anglesunits=\"deg\""}}))
                  .find("<rotateaxis>: anglesunits=\"deg\" (expected degrees or radians"), std::string::npos);
    EXPECT_NE(error_of(variant(f, {{"<size x=\"0.15\" y=\"0\" z=\"0.8\" />", "<size x=\"0.15\" y=\"0\" z=\"0\" />"}}))
                  .find("<shiftingzone>: the zone is flat (its x-z area is 0"), std::string::npos);
    EXPECT_NE(error_of(variant(f, {{"<vecz x=\"0\" y=\"0\" z=\"0.3\" />", ""}})).find("<shiftingzone>: missing <vecz>"),
              std::string::npos);
}

// velocity3: the parabola through (z, v), (z2, v2), (z3, v3), extrapolated as DualSPHysics does.
TEST(GencaseDsphCompat, InitialsParabolicProfile) {
    surge::test::TempDir d;
    const auto m = gen_text(d, variant("CaseInitials_Def.xml",
                                       {{"<velocity2 v=\"0\" v2=\"1\" z=\"0\" z2=\"0.4\"",
                                         "<velocity3 v=\"1\" v2=\"0.608\" v3=\"3\" z=\"0.1\" z2=\"0.2\" z3=\"0.3\""}}));
    // Through the points: v(z) = a z^2 + b z + c with a = 139.2, b = -45.68, c = 4.176.
    const double a = 139.2, b = -45.68, c = 4.176;
    std::size_t checked = 0;
    for (std::size_t i = 0; i < m.particles.size(); ++i)
        if (m.particles.type[i] == ParticleType::Fluid && m.particles.mk[i] == 1) {
            const double z = m.particles.pos[3 * i + 2];
            ASSERT_NEAR(m.particles.vel[3 * i], a * z * z + b * z + c, 1e-5 * (1 + std::abs(a * z * z))) << z;
            ++checked;
        }
    EXPECT_EQ(checked, 1000u);
}

TEST(GencaseDsphCompat, InitialVelocityIsTheRunsStart) {
    surge::test::TempDir d;
    const fs::path out = gencase_and_run(d, case_file("CaseInitials_Def.xml"), "0.002", "0.002");
    // After 2 ms (accelerations of order g change velocities by ~0.02 m/s), the top row of
    // mkfluid 0 (z = 0.4 at the start) still moves at about 1 m/s and mkfluid 1's fast part
    // at 0.5 m/s.
    const auto f = surge::h5::File::open_read((out / "out/part_0001.h5").string());
    const auto vel = f.read<float>("/particles/vel", 3);
    const auto pos = f.read<double>("/particles/pos", 3);
    const auto mk = f.read<std::uint16_t>("/particles/mk");
    double top = 0, fast = 0;
    std::size_t ntop = 0, nfast = 0;
    for (std::size_t i = 0; i < mk.size(); ++i) {
        if (mk[i] == 1 && pos[3 * i + 2] > 0.39 && pos[3 * i] > 0.2 && pos[3 * i] < 0.8) top += vel[3 * i], ++ntop;
        if (mk[i] == 2 && pos[3 * i] > 1.6 && pos[3 * i] < 1.9) fast += vel[3 * i], ++nfast;
    }
    ASSERT_GT(ntop, 0u);
    ASSERT_GT(nfast, 0u);
    EXPECT_NEAR(top / ntop, 1.0, 0.05);
    EXPECT_NEAR(fast / nfast, 0.5, 0.05);
}

// CaseDambreakMdbc_Def.xml: the same dam break with mDBC and a <normals> block. It is read,
// each active option gets one note, and the normals are those Surge computes from the
// geometry: identical to the case without the block.
TEST(GencaseDsphCompat, NormalsBlockIsReadAndReplacedByGeometryNormals) {
    surge::gencase::GenStats st;
    const auto m = surge::gencase::generate_case(case_file("CaseDambreakMdbc_Def.xml").string(), {}, &st);
    EXPECT_EQ(count_type(m, ParticleType::Fluid), kFluid);
    EXPECT_EQ(m.parameters.boundary, 2);
    EXPECT_TRUE(has_note(st, "normals <norgeometry> (line 50): not used: the normals come from the drawn solids"));
    EXPECT_TRUE(has_note(st, "normals <norplane mkbound=\"0\"> (line 59): not applied: Surge computes"));
    EXPECT_TRUE(has_note(st, "normals <norparts mkbound=\"0\"> (line 68): not applied"));
    EXPECT_FALSE(has_note(st, "<norset"));  // active="false": switched off, as in DualSPHysics
    std::size_t normal_notes = 0;
    for (const auto& n : st.notes) normal_notes += n.rfind("normals <", 0) == 0;
    EXPECT_EQ(normal_notes, 3u);

    std::string plain = surge::test::read_file(case_file("CaseDambreakMdbc_Def.xml"));
    plain.erase(plain.find("        <normals"), plain.find("</normals>") + 11 - plain.find("        <normals"));
    surge::test::TempDir d;
    const auto ref = gen_text(d, plain);
    ASSERT_EQ(ref.particles.size(), m.particles.size());
    EXPECT_EQ(ref.particles.normal, m.particles.normal);
    // The bed's top row points to its wall surface dp/2 above it (towards the water): (0, 0, 0.01).
    bool seen = false;
    for (std::size_t i = 0; i < m.particles.size(); ++i)
        if (m.particles.type[i] == ParticleType::Fixed && std::abs(m.particles.pos[3 * i] - 0.5) < 1e-9 &&
            std::abs(m.particles.pos[3 * i + 2]) < 1e-9) {
            EXPECT_NEAR(m.particles.normal[3 * i + 2], 0.01, 1e-6);
            seen = true;
        }
    EXPECT_TRUE(seen);
    // active="false" on <normals> itself: one note, nothing else.
    surge::test::TempDir d2;
    surge::gencase::GenStats st2;
    gen_text(d2, variant("CaseDambreakMdbc_Def.xml", {{"<normals active=\"true\">", "<normals active=\"false\">"}}), &st2);
    ASSERT_EQ(st2.notes.size(), 1u);
    EXPECT_NE(st2.notes[0].find("switched off"), std::string::npos);
}

namespace {
// The --check line of `what` (an element path or path@attr="value"), or "".
std::string check_line(const std::string& out, const std::string& what) {
    std::istringstream in(out);
    for (std::string l; std::getline(in, l);) {
        const auto at = l.find(what);
        if (at != std::string::npos && at >= 25 && l[at - 1] == ' ' &&
            (at + what.size() == l.size() || l[at + what.size()] == ' ' || l[at + what.size()] == '='))
            return l;
    }
    return "";
}
}  // namespace

// CaseCheckClasses_Def.xml holds one element of each class; --check lists each with its
// line, status and reason, goes on past the refused ones, and exits 1 (gencase would refuse).
TEST(GencaseDsphCompat, CheckListsEveryElementWithItsStatus) {
    const auto r = surge::test::run_surge("gencase --check '" + case_file("CaseCheckClasses_Def.xml").string() + "'");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    const std::string& o = r.output;
    auto expect = [&](const std::string& what, int line, const std::string& status, const std::string& why) {
        const std::string l = check_line(o, what);
        ASSERT_FALSE(l.empty()) << what << " not listed in\n" << o;
        char head[64];
        std::snprintf(head, sizeof head, "%5d  %-17s ", line, status.c_str());
        EXPECT_EQ(l.rfind(head, 0), 0u) << "expected '" << head << "' for " << what << ", got: " << l;
        EXPECT_NE(l.find(why), std::string::npos) << "expected '" << why << "' in: " << l;
    };
    expect("casedef/constantsdef/rhop0", 9, "used", "");
    expect("casedef/constantsdef/rhop0@value", 9, "used", "");
    expect("casedef/geometry/definition@dp", 16, "used", "");
    expect("execution/parameters/parameter[TimeMax]", 49, "used", "");
    expect("casedef/normals", 43, "used differently", "Surge computes the mDBC normals from the drawn geometry");
    expect("casedef/normals/norplane", 44, "used differently", "not applied: Surge computes every boundary particle's normal");
    expect("casedef/normals/norplane/point", 44, "ignored", "part of casedef/normals/norplane, which Surge replaces");
    expect("casedef/geometry/commands/mainlist/drawbeach", 27, "used differently", "closed x-z profile swept across the domain");
    expect("casedef/mkconfig/mkorientbound", 13, "ignored", "orientation of GenCase's output axes");
    expect("casedef/floatings/floating/masspart", 35, "ignored", "massbody / particle count");
    expect("casedef/_floatings", 37, "ignored", "switched off");
    expect("casedef/geometry/commands/mainlist/drawbox@colour", 25, "ignored", "not read by Surge");
    expect("execution/parameters/parameter[SavePosDouble]", 50, "ignored", "output setting");
    expect("casedef/initials/densitymesh", 41, "refused", "not supported: Surge applies <velocity>, <moverandom>, <move> (fluid), <densityuniform>");
    expect("casedef/geometry/commands/mainlist/drawellipsoid", 30, "refused", "unknown element inside <mainlist>");
    EXPECT_TRUE(check_line(o, "casedef/_floatings/floating").empty()) << "a switched-off element's content is not listed";
    // Every element of the file has a line: 50 elements less the contents of _floatings and of
    // the unknown drawellipsoid (one each).
    std::size_t elements = 0;
    std::istringstream in(o);
    for (std::string l; std::getline(in, l);)
        if (l.size() > 25 && std::isdigit(static_cast<unsigned char>(l[4])) && l.find('@') == std::string::npos) ++elements;
    EXPECT_EQ(elements, 48u) << o;
    EXPECT_NE(o.find("summary: "), std::string::npos);
    EXPECT_EQ(o.find("unchecked"), std::string::npos) << "nothing should stop the reader before the end\n" << o;

    // Without the two refused elements the case is accepted: exit 0, nothing refused.
    surge::test::TempDir d;
    surge::test::write_file(d / "ok_Def.xml",
                            variant("CaseCheckClasses_Def.xml",
                                    {{"<densitymesh mkfluid=\"0\" />", ""},
                                     {"<drawellipsoid radius=\"0.05\"><point x=\"0.5\" y=\"0\" z=\"0.5\" /></drawellipsoid>", ""}}));
    const auto ok = surge::test::run_surge("gencase --check '" + (d / "ok_Def.xml").string() + "'");
    EXPECT_EQ(ok.exit_code, 0) << ok.output;
    EXPECT_NE(ok.output.find(", 0 refused"), std::string::npos) << ok.output;
    // A bad value stops the reader: it is refused with gencase's message, what follows unchecked.
    surge::test::write_file(d / "bad_Def.xml", variant("CaseCheckClasses_Def.xml", {{"<coefh value=\"1.0\" />", "<coefh value=\"x\" />"}}));
    const auto bad = surge::test::run_surge("gencase --check '" + (d / "bad_Def.xml").string() + "'");
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_NE(check_line(bad.output, "casedef/constantsdef/coefh").find("refused"), std::string::npos) << bad.output;
    EXPECT_NE(check_line(bad.output, "casedef/geometry/definition").find("unchecked"), std::string::npos) << bad.output;
    EXPECT_NE(bad.output.find("gencase stops with: "), std::string::npos);
    // The reader reads the parameters (line 49) before the mainlist (lines 22-30): stopped at a
    // parameter, the drawings above it are not reached, so they are unchecked, not "not read".
    surge::test::write_file(d / "badpar_Def.xml",
                            variant("CaseCheckClasses_Def.xml", {{"<parameter key=\"TimeMax\" value=\"1\" />",
                                                                  "<parameter key=\"TimeMax\" value=\"x\" />"}}));
    const auto badpar = surge::test::run_surge("gencase --check '" + (d / "badpar_Def.xml").string() + "'");
    EXPECT_EQ(badpar.exit_code, 1);
    EXPECT_NE(check_line(badpar.output, "execution/parameters/parameter[TimeMax]").find("refused"), std::string::npos)
        << badpar.output;
    for (const char* drawn : {"casedef/geometry/commands/mainlist/setmkfluid", "casedef/geometry/commands/mainlist/drawbox"}) {
        const std::string l = check_line(badpar.output, drawn);
        EXPECT_NE(l.find("unchecked"), std::string::npos) << drawn << "\n" << badpar.output;
        EXPECT_NE(l.find("not reached: gencase stops at line 49 first"), std::string::npos) << l;
    }
    // What the table knows stays known.
    EXPECT_NE(check_line(badpar.output, "casedef/mkconfig/mkorientbound").find("ignored"), std::string::npos);
    EXPECT_EQ(badpar.output.find("not read by Surge"), std::string::npos) << badpar.output;
}

// lattice 2 (body-centred): a second particle at the centre of every lattice cell whose
// corners are all one drawn region, each particle carrying rhop0 dp^D / 2.
TEST(GencaseDsphCompat, Lattice2BodyCentred) {
    const std::string f = "CaseDambreakGiven_Def.xml";
    const std::string lat1 = "<lattice bound=\"1\" fluid=\"1\" />";
    {   // bound 2: the bed's 3 layers give 2 rows of 54 cells, each side wall 2 columns of 30
        // cells above the bed: 108 + 120 more boundary particles; the fluid unchanged.
        surge::test::TempDir d;
        surge::gencase::GenStats st;
        const auto m = gen_text(d, variant(f, {{lat1, "<lattice bound=\"2\" fluid=\"1\" />"}}), &st);
        EXPECT_EQ(count_type(m, ParticleType::Fixed), kBound + 108 + 120);
        EXPECT_EQ(count_type(m, ParticleType::Fluid), kFluid);
        EXPECT_DOUBLE_EQ(m.constants.massbound, 1000 * 0.02 * 0.02 / 2);
        EXPECT_DOUBLE_EQ(m.constants.massfluid, 1000 * 0.02 * 0.02);
        // The centres sit half a spacing off the points in x and z.
        std::size_t centres = 0;
        for (std::size_t i = 0; i < m.particles.size(); ++i)
            if (m.particles.type[i] == ParticleType::Fixed && std::abs(std::remainder(m.particles.pos[3 * i], 0.02)) > 0.009) {
                EXPECT_NEAR(std::abs(std::remainder(m.particles.pos[3 * i + 2], 0.02)), 0.01, 1e-9);
                ++centres;
            }
        EXPECT_EQ(centres, 228u);
        EXPECT_TRUE(has_note(st, "constantsdef lattice bound=\"2\" (body-centred): 228 boundary particles added"));
    }
    {   // fluid 2: 15 x 15 points and 14 x 14 centres.
        surge::test::TempDir d;
        const auto m = gen_text(d, variant(f, {{lat1, "<lattice bound=\"1\" fluid=\"2\" />"}}));
        EXPECT_EQ(count_type(m, ParticleType::Fluid), kFluid + 14 * 14);
        EXPECT_EQ(count_type(m, ParticleType::Fixed), kBound);
        for (std::size_t i = 0; i < m.particles.size(); ++i)
            ASSERT_FLOAT_EQ(m.particles.mass[i], m.particles.type[i] == ParticleType::Fluid ? 0.2f : 0.4f);
    }
    {   // Floating boxes on a body-centred boundary lattice: 36 points + 25 centres, mass
        // rhopbody * count * dp^2 / 2.
        surge::test::TempDir d;
        const auto m = gen_text(d, variant("CaseFloatingBoxes_Def.xml", {{"<rhop0 value=\"1000\" />",
                                                                          "<lattice bound=\"2\" fluid=\"1\" /><rhop0 value=\"1000\" />"}}));
        ASSERT_EQ(m.floatings.size(), 4u);
        EXPECT_EQ(m.floatings[0].particle_count, 61u);
        EXPECT_NEAR(m.floatings[0].mass, 500 * 61 * 0.0004 / 2, 1e-9);
    }
    {   // Anything but 1 or 2 is refused.
        surge::test::TempDir d;
        EXPECT_THROW(gen_text(d, variant(f, {{lat1, "<lattice bound=\"3\" fluid=\"1\" />"}})), surge::InputError);
    }
}

TEST(GencaseDsphCompat, Lattice2CaseRuns) {
    surge::test::TempDir d;
    surge::test::write_file(d / "c_Def.xml", variant("CaseDambreakGiven_Def.xml", {{"<lattice bound=\"1\" fluid=\"1\" />",
                                                                                 "<lattice bound=\"2\" fluid=\"2\" />"}}));
    const fs::path out = gencase_and_run(d, d / "c_Def.xml", "0.003", "0.001");
    const std::string log = surge::test::read_file(out / "out/run.log");
    EXPECT_NE(log.find("2-D, " + std::to_string(kBound + 228 + kFluid + 196) + " particles (421 fluid)"), std::string::npos) << log;
    EXPECT_NE(log.find("excluded 0"), std::string::npos) << log;
}

// surge scale copies relativeweight (a density ratio) and mk lists as written.
TEST(GencaseDsphCompat, ScaleKeepsRelativeWeightAndMkLists) {
    surge::test::TempDir d;
    const auto r = surge::test::run_surge("scale '" + case_file("CaseFloatingBoxes_Def.xml").string() + "' 2 -o '" +
                                          (d / "x2_Def.xml").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string s = surge::test::read_file(d / "x2_Def.xml");
    EXPECT_NE(s.find("<floating mkbound=\"51-53\" relativeweight=\"0.5\""), std::string::npos) << s;
    // The scaled case generates: each box 2 x 0.1 m at dp 0.04, 36 particles, 0.5 rhop0.
    fs::copy_file(case_file("Floating_Materials.xml"), d / "Floating_Materials.xml");
    const auto m = surge::gencase::generate_case((d / "x2_Def.xml").string(), {});
    ASSERT_EQ(m.floatings.size(), 4u);
    EXPECT_EQ(m.floatings[0].particle_count, 36u);
    EXPECT_NEAR(m.floatings[0].mass, 500 * 36 * 0.04 * 0.04, 1e-9);
}

// CaseMovingBodies_Def.xml: a dam break with a flap swinging by mvrotsinu (after a 5 ms
// wait) and a block following CaseMovingBodies_motion.csv (mvrectfile). The run's last part
// file holds every moving particle where the closed-form pose puts its initial position:
// flap: a turn by 10 deg sin(2 pi 4 (t - 0.005)) about axisp1 -> axisp2 = +y through
// (0.72, 0, 0.06), clockwise seen along +y as DualSPHysics turns (a right-hand turn about -y,
// solver/src/waves/motion.cpp); block:
// the file's (x, z) at t, linear between the rows at 0.01 and 0.05 s. Positions are doubles
// computed as R r0 + T from the same formula, so they agree to round-off (1e-12 m); the
// velocities are stored as float (7 digits: 1e-6 m/s on speeds below 0.1 m/s).
TEST(GencaseDsphCompat, MovingBodiesFollowRotSinuAndRectFile) {
    surge::test::TempDir d;
    const fs::path out = gencase_and_run(d, case_file("CaseMovingBodies_Def.xml"), "0.03", "0.01");
    const surge::CaseModel m = surge::read_case_file((out / "case.h5").string());
    // The run log says how the flap turns (its sense changed on 2026-12-18).
    EXPECT_NE(surge::test::read_file(out / "out/run.log").find("note: motions about an axis turn clockwise seen from axisp1"),
              std::string::npos);
    ASSERT_EQ(m.motions.size(), 2u);
    EXPECT_EQ(m.motions[1].segments.back().sample_time.size(), 3u);  // the rows are in the case
    const auto f = surge::h5::File::open_read((out / "out/part_0003.h5").string());
    const double t = f.attr_double("/", "time");
    ASSERT_NEAR(t, 0.03, 1e-3);
    const auto id = f.read<std::uint32_t>("/particles/id");
    const auto pos = f.read<double>("/particles/pos", 3);
    const auto vel = f.read<float>("/particles/vel", 3);
    const auto mk = f.read<std::uint16_t>("/particles/mk");
    const int mk_flap = m.mkboundfirst + 1, mk_block = m.mkboundfirst + 2;
    const double om = 2 * M_PI * 4, amp = 10 * M_PI / 180, tau = t - 0.005;
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(amp * std::sin(om * tau), -Vec3::UnitY()).toRotationMatrix();
    const Vec3 axis(0.72, 0, 0.06), w = amp * om * std::cos(om * tau) * -Vec3::UnitY();
    const double s = (t - 0.01) / 0.04;
    const Vec3 shift(0.004 + s * 0.006, 0, -0.006 * s), block_vel(0.006 / 0.04, 0, -0.006 / 0.04);
    std::size_t nflap = 0, nblock = 0;
    for (std::size_t i = 0; i < id.size(); ++i) {
        if (mk[i] != mk_flap && mk[i] != mk_block) continue;
        const Vec3 r0 = m.particles.position(id[i]);  // ids are the case's indices
        ASSERT_EQ(m.particles.mk[id[i]], mk[i]);
        const Vec3 r(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]), v(vel[3 * i], vel[3 * i + 1], vel[3 * i + 2]);
        const bool flap = mk[i] == mk_flap;
        const Vec3 want = flap ? Vec3(rot * (r0 - axis) + axis) : Vec3(r0 + shift);
        const Vec3 want_v = flap ? Vec3(w.cross(r - axis)) : block_vel;
        EXPECT_LT((r - want).norm(), 1e-12) << "mk " << mk[i] << " id " << id[i];
        EXPECT_LT((v - want_v).norm(), 1e-6) << "mk " << mk[i] << " id " << id[i];
        ++(flap ? nflap : nblock);
    }
    // 3 x 11 flap particles (0.04 and 0.2 m at dp 0.02), 4 x 4 block particles.
    EXPECT_EQ(nflap, 33u);
    EXPECT_EQ(nblock, 16u);
}

// CaseDamping_Def.xml: a <dampingbox> open to +x only and a <dampingcylinder> with its axis
// along y, in water that starts at 0.5 m/s. redumax 1e6 makes dt redumax >> 1, so wherever
// the damping is full the factor clamps to 0 and the part file shows the fluid at rest:
// x >= 1.6 (the box's outer face and its overlimit), and 0.14 <= rho <= 0.18 from the
// cylinder's axis. Between them and in the cylinder's free core (rho < 0.12) the water
// still moves at 0.5 m/s after the 5 steps of 0.5 ms (gravity changes it by 5 mm/s).
TEST(GencaseDsphCompat, DampingBoxAndCylinderAbsorbWhereDualSphysicsDoes) {
    surge::test::TempDir d;
    const auto m = gen_text(d, surge::test::read_file(case_file("CaseDamping_Def.xml")));
    ASSERT_EQ(m.damping.size(), 0u);
    ASSERT_EQ(m.damping_boxes.size(), 1u);
    ASSERT_EQ(m.damping_cylinders.size(), 1u);
    const auto& b = m.damping_boxes[0];
    EXPECT_TRUE(b.right);
    EXPECT_FALSE(b.left || b.front || b.back || b.bottom || b.top);
    EXPECT_EQ(b.limitmax_end, Vec3(1.6, 1, 1));
    EXPECT_EQ(b.overlimit, 1);
    EXPECT_EQ(b.redumax, 1e6);
    const auto& c = m.damping_cylinders[0];
    EXPECT_EQ(c.radius_min, 0.12);
    EXPECT_EQ(c.radius_max, 0.14);
    EXPECT_EQ(c.factorxyz, Vec3(1, 1, 1));   // the default

    const fs::path out = gencase_and_run(d, case_file("CaseDamping_Def.xml"), "0.0005", "0.0005");
    const auto f = surge::h5::File::open_read((out / "out/part_0001.h5").string());
    const auto vel = f.read<float>("/particles/vel", 3);
    const auto pos = f.read<double>("/particles/pos", 3);
    const auto type = f.read<std::uint8_t>("/particles/type");
    std::size_t in_box = 0, in_ring = 0, in_core = 0, between = 0;
    for (std::size_t i = 0; i < type.size(); ++i) {
        if (type[i] != std::uint8_t(ParticleType::Fluid)) continue;
        const Vec3 r(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
        const Vec3 v(vel[3 * i], vel[3 * i + 1], vel[3 * i + 2]);
        const double rho = std::hypot(r.x() - 0.6, r.z() - 0.25);
        if (r.x() >= 1.6) {
            EXPECT_EQ(v.norm(), 0.0) << "x " << r.x();
            ++in_box;
        } else if (rho >= 0.14 && rho <= 0.18) {
            EXPECT_EQ(v.norm(), 0.0) << "rho " << rho;
            ++in_ring;
        } else if (rho < 0.05) {
            EXPECT_NEAR(v.x(), 0.5, 0.05) << "rho " << rho;
            ++in_core;
        } else if (r.x() > 0.95 && r.x() < 1.2) {
            EXPECT_NEAR(v.x(), 0.5, 0.05) << "x " << r.x();
            ++between;
        }
    }
    // The lattice is x = -0.1 + k dp: 16 columns from x = 1.6 to the fluid's end at 1.9, 25
    // rows (z = 0.02 ... 0.5); a ring and a disc of it; 12 columns from 0.96 to 1.18.
    EXPECT_EQ(in_box, 16u * 25u);
    EXPECT_GT(in_ring, 80u);
    EXPECT_GT(in_core, 10u);
    EXPECT_EQ(between, 12u * 25u);
}

namespace {
// The rows of out/gauges/NAME.csv after the header: time, fx, fy, fz.
std::vector<std::array<double, 4>> force_rows(const fs::path& file) {
    std::istringstream in(surge::test::read_file(file));
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "time [s],fx [N/m],fy [N/m],fz [N/m]") << file;
    std::vector<std::array<double, 4>> rows;
    while (std::getline(in, line)) {
        std::array<double, 4> r{};
        char c;
        std::istringstream ls(line);
        ls >> r[0] >> c >> r[1] >> c >> r[2] >> c >> r[3];
        rows.push_back(r);
    }
    return rows;
}
}  // namespace

// CaseTankForce_Def.xml: still water 0.2 m deep in a 2-D tank, <force> gauges on the bed
// with the left wall (mkbound 0) and on the right wall (mkbound 1), every 2.5 ms from 0.05 s.
// The gauge sums the very pair terms the fluid feels from the wall, so what it reads is the
// walls' whole push on the water; at rest, averaged over 0.15 s (about ten acoustic periods
// 2H/c of the tank), that push balances the weight exactly and the two side thrusts each
// other: 1 % leaves room for what is left of the start's oscillation, far less than a
// missing or doubled term would give. The thrust itself is rho0 g H^2 / 2 with H = 40 dp,
// the depth the rows stand for; where the free surface and the bed lie within a particle
// is uncertain by dp/2 each, so 2 x dp/H = 5 % bounds it at H/dp = 40.
TEST(GencaseDsphCompat, ForceGaugesReadTheWeightAndTheHydrostaticThrust) {
    surge::test::TempDir d;
    const auto m = gen_text(d, surge::test::read_file(case_file("CaseTankForce_Def.xml")));
    ASSERT_EQ(m.gauges.size(), 2u);
    EXPECT_EQ(m.gauges[0].kind, "force");
    EXPECT_EQ(m.gauges[1].mkbound, 1);
    const std::size_t nfluid = count_type(m, ParticleType::Fluid);
    ASSERT_EQ(nfluid, 99u * 40u);

    const fs::path out = gencase_and_run(d, case_file("CaseTankForce_Def.xml"), "0.2", "0.2");
    const auto bed = force_rows(out / "out/gauges/Bed.csv"), right = force_rows(out / "out/gauges/RightWall.csv");
    ASSERT_EQ(bed.size(), right.size());
    ASSERT_EQ(bed.size(), 61u);   // 0.05, 0.0525, ..., 0.2
    double fx0 = 0, fz0 = 0, fx1 = 0, fz1 = 0;
    for (std::size_t i = 0; i < bed.size(); ++i) {
        EXPECT_EQ(bed[i][0], right[i][0]);
        EXPECT_EQ(bed[i][2], 0.0);   // 2-D: nothing across the plane
        fx0 += bed[i][1], fz0 += bed[i][3], fx1 += right[i][1], fz1 += right[i][3];
    }
    const double n = double(bed.size()), g = 9.81, rho0 = 1000, dp = 0.005, H = 40 * dp;
    fx0 /= n, fz0 /= n, fx1 /= n, fz1 /= n;
    const double weight = double(nfluid) * rho0 * dp * dp * g;   // 971.1 N/m
    const double thrust = 0.5 * rho0 * g * H * H;                 // 196.2 N/m
    EXPECT_NEAR(-(fz0 + fz1), weight, 0.01 * weight);
    EXPECT_NEAR(fx0 + fx1, 0, 0.01 * thrust);
    EXPECT_NEAR(fx1, thrust, 0.05 * thrust);
    EXPECT_GT(fx1, 0);   // the water pushes the right wall outwards
}

// CasePistonSpectrum_Def.xml: an irregular-wave piston with DualSPHysics' default
// discretization (stretched, drawn as random with a note) and its series outputs (ignored).
// The run is tests/post/test_irregular_waves_case.cpp.
TEST(GencaseDsphCompat, PistonSpectrumIsRead) {
    surge::test::TempDir d;
    surge::gencase::GenStats st;
    const auto m = gen_text(d, surge::test::read_file(case_file("CasePistonSpectrum_Def.xml")), &st);
    ASSERT_EQ(m.spectrum_pistons.size(), 1u);
    const auto& p = m.spectrum_pistons[0];
    EXPECT_EQ(p.spectrum, "pierson-moskowitz");   // read in any case
    EXPECT_EQ(p.discretization, "stretched");     // the default
    EXPECT_EQ(p.waves, 20);
    EXPECT_EQ(p.randomseed, 5);
    EXPECT_EQ(p.start, 0.05);
    EXPECT_EQ(p.serieini, 1.5);
    EXPECT_TRUE(p.serieini_autofit);
    EXPECT_EQ(p.ramptime, 0.5);
    EXPECT_EQ(p.peakcoef, 3.3);                   // the default
    EXPECT_TRUE(has_note(st, "discretization stretched is drawn as random"));
    EXPECT_EQ(count_type(m, ParticleType::Moving), 4u * 25u);   // the piston: x 0.05-0.08, z 0.01-0.25 at dp 0.01
}

// CaseFlap_Def.xml: a regular-wave flap hinged below the bed, and the same paddle as an
// irregular-wave flap (flap_spectrum, switched on in a variant); the runs are
// tests/post/test_flap_waves_case.cpp. A flap takes no pistondir or waveorder, and its hinge
// must be two points apart, below the still water, and along y in 2-D.
TEST(GencaseDsphCompat, FlapAndFlapSpectrumAreRead) {
    surge::test::TempDir d0, d1;
    const std::string f = "CaseFlap_Def.xml";
    const auto m = gen_text(d0, surge::test::read_file(case_file(f)));
    ASSERT_EQ(m.regular_flaps.size(), 1u);
    EXPECT_TRUE(m.spectrum_flaps.empty());
    EXPECT_TRUE(m.regular_pistons.empty());
    const auto& r = m.regular_flaps[0];
    EXPECT_EQ(r.wave.mkbound, 10);
    EXPECT_EQ(r.wave.start, 0.05);
    EXPECT_EQ(r.wave.depth, 0.15);
    EXPECT_EQ(r.wave.waveheight, 0.03);
    EXPECT_EQ(r.wave.waveperiod, 0.8);
    EXPECT_EQ(r.wave.phase, 0.5);
    EXPECT_EQ(r.wave.ramp, 0.2);
    EXPECT_EQ(r.hinge.variabledraft, -0.02);
    EXPECT_EQ(r.hinge.axis0, surge::Vec3(0.085, 0, -0.02));
    EXPECT_EQ(r.hinge.axis1, surge::Vec3(0.085, 1, -0.02));
    EXPECT_EQ(m.wavemaker_mkbounds(), std::vector<int>{10});
    EXPECT_EQ(count_type(m, ParticleType::Moving), 4u * 25u);   // the paddle: x 0.05-0.08, z 0.01-0.25 at dp 0.01

    const auto s = gen_text(d1, variant(f, {{"<flap>", "<flap active=\"false\">"}, {"<flap_spectrum active=\"false\">", "<flap_spectrum>"}}));
    ASSERT_EQ(s.spectrum_flaps.size(), 1u);
    EXPECT_TRUE(s.regular_flaps.empty());
    const auto& q = s.spectrum_flaps[0];
    EXPECT_EQ(q.wave.spectrum, "jonswap");
    EXPECT_EQ(q.wave.discretization, "regular");
    EXPECT_EQ(q.wave.waves, 20);
    EXPECT_EQ(q.wave.serieini, 1.5);
    EXPECT_TRUE(q.wave.serieini_autofit);
    EXPECT_EQ(q.hinge.variabledraft, -0.02);

    EXPECT_NE(error_of(variant(f, {{"<flapaxis1 x=\"0.085\" y=\"1\" z=\"-0.02\" />\n                    <waveheight",
                                    "<flapaxis1 x=\"0.085\" y=\"1\" z=\"0.5\" />\n                    <waveheight"}}))
                  .find("a 2-D flap turns about an axis along y"), std::string::npos);
    EXPECT_NE(error_of(variant(f, {{"<flapaxis1 x=\"0.085\" y=\"1\" z=\"-0.02\" />\n                    <waveheight", "<waveheight"}}))
                  .find("missing <flapaxis0> or <flapaxis1>"), std::string::npos);
    EXPECT_NE(error_of(variant(f, {{"<variabledraft value=\"-0.02\" />\n                    <flapaxis0", "<variabledraft value=\"0.15\" />\n                    <flapaxis0"}}))
                  .find("variabledraft (the hinge's height above the bed) must be below the depth"), std::string::npos);
    const std::string dir = error_of(variant(f, {{"<gainstroke value=\"1\" />", "<pistondir x=\"1\" y=\"0\" z=\"0\" />"}}));
    EXPECT_NE(dir.find("_Def.xml:53: <pistondir>: unknown element inside <flap>"), std::string::npos) << dir;
    EXPECT_NE(error_of(variant(f, {{"<gainstroke value=\"1\" />", "<waveorder value=\"2\" />"}}))
                  .find("unknown element inside <flap>"), std::string::npos);
}

// CaseChronoLinks_Def.xml: link_hinge, link_linearspring (with savevtk, ignored),
// link_coulombdamping and link_spheric (one end only: the world) between chrono bodies named
// by id, "domain" and a bodyfixed standing for the fixed world; a switched-off link_pulley
// is left out. The run is tests/post/test_chrono_links_case.cpp. Each bad link is refused on
// its line.
TEST(GencaseDsphCompat, ChronoLinksAreRead) {
    surge::test::TempDir d;
    const std::string f = "CaseChronoLinks_Def.xml";
    const auto m = gen_text(d, surge::test::read_file(case_file(f)));
    ASSERT_EQ(m.links.size(), 4u);
    const auto& h = m.links[0];
    EXPECT_EQ(h.kind, "hinge");
    EXPECT_EQ(h.name, "link_hinge flap-domain");
    EXPECT_EQ(h.mkbound1, 51);
    EXPECT_EQ(h.mkbound2, -1);
    EXPECT_EQ(h.point1, surge::Vec3(0.63, 0, 0.03));
    EXPECT_EQ(h.axis, surge::Vec3(0, 1, 0));
    EXPECT_EQ(h.stiffness, 5);
    EXPECT_EQ(h.damping, 0.5);
    const auto& s = m.links[1];
    EXPECT_EQ(s.kind, "linearspring");
    EXPECT_EQ(s.mkbound1, -1);   // the bodyfixed "bed"
    EXPECT_EQ(s.mkbound2, 52);
    EXPECT_EQ(s.point2, surge::Vec3(1.4, 0, 0.3));
    EXPECT_EQ(s.stiffness, 200);
    EXPECT_EQ(s.damping, 2);
    EXPECT_EQ(s.rest_length, 0.25);
    const auto& c = m.links[2];
    EXPECT_EQ(c.kind, "coulombdamping");
    EXPECT_EQ(c.damping, 0.2);
    EXPECT_NEAR(c.rest_length, 0.4, 1e-15);   // none given: the points' distance
    const auto& b = m.links[3];
    EXPECT_EQ(b.kind, "spheric");
    EXPECT_EQ(b.mkbound1, 53);
    EXPECT_EQ(b.mkbound2, -1);   // no idbody2: the world
    EXPECT_EQ(b.damping, 0.01);
    EXPECT_EQ(b.stiffness, 0);   // the default

    auto err = [&](const std::string& from, const std::string& to) { return error_of(variant(f, {{from, to}})); };
    std::string e = err("<link_hinge idbody1=\"flap\"", "<link_hinge idbody1=\"flop\"");
    EXPECT_NE(e.find("<link_hinge>: idbody1 \"flop\" is no chrono body (expected domain or one of: bed, bob, buoy, flap)"),
              std::string::npos) << e;
    e = err("<rotvector x=\"0\" y=\"1\" z=\"0\" />\n                    <stiffness value=\"5\" />",
            "<rotvector x=\"1\" y=\"0\" z=\"0\" />\n                    <stiffness value=\"5\" />");
    EXPECT_NE(e.find("<rotvector>: a 2-D case hinges about y only"), std::string::npos) << e;
    e = err("<stiffness value=\"200\" />", "<stiffness><k time=\"0\" value=\"0\" /><k time=\"5\" value=\"100\" /></stiffness>");
    EXPECT_NE(e.find("<stiffness>: a stiffness varying in time (a table or a file) is not supported"), std::string::npos) << e;
    e = err("<link_coulombdamping idbody1=\"buoy\" idbody2=\"domain\">", "<link_coulombdamping idbody1=\"bed\" idbody2=\"domain\">");
    EXPECT_NE(e.find("both ends are fixed"), std::string::npos) << e;
    e = err("<link_pulley idbody1=\"flap\" idbody2=\"buoy\" active=\"false\">", "<link_pulley idbody1=\"flap\" idbody2=\"buoy\">");
    EXPECT_NE(e.find("<link_pulley>: not supported: Surge links bodies with link_hinge, link_spheric"), std::string::npos) << e;
    e = err("<damping value=\"0.5\" />", "<damping value=\"-0.5\" />");
    EXPECT_NE(e.find("damping must not be negative"), std::string::npos) << e;
}

// <initials><move> (fluid) and <densityuniform>, each with <onlypos>, on CaseInitials_Def.xml:
// against the case without them, exactly the selected particles move by the given vector,
// or get the given density in place of the hydrostatic one; a boundary <move> is refused.
TEST(GencaseDsphCompat, InitialsMoveAndDensityUniform) {
    surge::test::TempDir d0, d1;
    const auto base = gen_text(d0, surge::test::read_file(case_file("CaseInitials_Def.xml")));
    surge::gencase::GenStats st;
    const auto m = gen_text(d1, variant("CaseInitials_Def.xml",
                                        {{"<moverandom mkfluid=\"1\"",
                                          "<move mkfluid=\"0\" x=\"0.004\" y=\"0\" z=\"-0.003\"><onlypos><posmax x=\"0.5\" /></onlypos></move>"
                                          "<densityuniform mkfluid=\"1\" rhop=\"1003\"><onlypos><posmin x=\"1.5\" /></onlypos></densityuniform>"
                                          "<moverandom mkfluid=\"1\""}}),
                            &st);
    ASSERT_EQ(m.particles.size(), base.particles.size());
    std::size_t moved = 0, dense = 0;
    for (std::size_t i = 0; i < m.particles.size(); ++i) {
        const Vec3 r0 = base.particles.position(i), r = m.particles.position(i);
        const bool fluid0 = base.particles.type[i] == ParticleType::Fluid && base.particles.mk[i] == base.mkfluidfirst;
        const bool fluid1 = base.particles.type[i] == ParticleType::Fluid && base.particles.mk[i] == base.mkfluidfirst + 1;
        if (fluid0 && r0.x() <= 0.5) {
            EXPECT_LE((r - r0 - Vec3(0.004, 0, -0.003)).norm(), 1e-15) << i;
            ++moved;
        } else {
            EXPECT_EQ(r, r0) << i;
        }
        if (fluid1 && r0.x() >= 1.5) {
            EXPECT_EQ(m.particles.rho[i], 1003.0f) << i;
            ++dense;
        } else if (!(fluid0 && r0.x() <= 0.5)) {
            EXPECT_EQ(m.particles.rho[i], base.particles.rho[i]) << i;
        }
    }
    // mkfluid 0 lies on the lattice x = -0.1 + k 0.02 from x = 0.02 (the left wall takes x = 0)
    // in 20 rows (z = 0.02 ... 0.4): 25 columns up to x = 0.5. mkfluid 1's selection is
    // counted from the base case's positions (its random jitter comes later in the file).
    EXPECT_EQ(moved, 25u * 20u);
    EXPECT_GT(dense, 0u);
    EXPECT_TRUE(has_note(st, "moved by (0.004, 0, -0.003) m for 500 particles"));
    EXPECT_TRUE(has_note(st, "density set to 1003 kg/m^3"));
    EXPECT_NE(error_of(variant("CaseInitials_Def.xml", {{"<moverandom mkfluid=\"1\"", "<move mkbound=\"0\" x=\"0.1\" /><moverandom mkfluid=\"1\""}}))
                  .find("move of boundary particles is not supported"),
              std::string::npos);
}

// <initials><densitygradient> and <densitydepth> on CaseInitials_Def.xml: mkfluid 0 gets
// 1000 + 10 z kg/m^3 from the gradient through (0, 0, 0) at 1000 and (0, 0, 0.4) at 1004;
// mkfluid 1 the Tait hydrostatic density below a still water at z = 0.5 for its own rhop0,
// gamma, b and a tilted gravity g, written here as rhop0 (1 + rhop0 (r - r_swl).g / b)^(1/gamma)
// (the reader's form is along g/|g|); then mkfluid 0 without posswl, whose still water is its
// highest particle, with the case's constants. Densities are floats: 1e-4 kg/m^3 is 1.6 of
// their last bits at 1000.
TEST(GencaseDsphCompat, InitialsDensityGradientAndDepth) {
    surge::test::TempDir d0, d1, d2;
    const auto base = gen_text(d0, surge::test::read_file(case_file("CaseInitials_Def.xml")));
    surge::gencase::GenStats st;
    const auto m = gen_text(d1, variant("CaseInitials_Def.xml",
                                        {{"<moverandom mkfluid=\"1\"",
                                          "<densitygradient mkfluid=\"0\"><pos1 x=\"0\" y=\"0\" z=\"0\" rhop=\"1000\" />"
                                          "<pos2 x=\"0\" y=\"0\" z=\"0.4\" rhop=\"1004\" /></densitygradient>"
                                          "<densitydepth mkfluid=\"1\"><posswl x=\"0\" y=\"0\" z=\"0.5\" />"
                                          "<gravity x=\"1\" y=\"0\" z=\"-9.81\" /><rhop0 value=\"1100\" />"
                                          "<gamma value=\"6.7\" /><b value=\"2e5\" /></densitydepth>"
                                          "<moverandom mkfluid=\"1\""}}),
                            &st);
    ASSERT_EQ(m.particles.size(), base.particles.size());
    const surge::Vec3 g(1, 0, -9.81), swl(0, 0, 0.5);
    std::size_t n0 = 0, n1 = 0;
    for (std::size_t i = 0; i < m.particles.size(); ++i) {
        const surge::Vec3 r = m.particles.position(i);
        const float rho = m.particles.rho[i];
        if (m.particles.type[i] != ParticleType::Fluid) {
            EXPECT_EQ(rho, base.particles.rho[i]) << i;
        } else if (m.particles.mk[i] == m.mkfluidfirst) {
            EXPECT_NEAR(rho, 1000 + 10 * r.z(), 1e-4) << i;
            ++n0;
        } else {
            EXPECT_NEAR(rho, 1100 * std::pow(1 + 1100 * (r - swl).dot(g) / 2e5, 1 / 6.7), 1e-4) << i;
            ++n1;
        }
    }
    EXPECT_EQ(n0, 50u * 20u);   // x 0.02 ... 1.0 (50 columns), z 0.02 ... 0.4 (20 rows)
    EXPECT_GT(n1, 0u);
    EXPECT_TRUE(has_note(st, "initials <densitygradient> (line 47): density from 1000 to 1004 kg/m^3 along (0, 0, 0) -> (0, 0, 0.4) for 1000 particles"));
    EXPECT_TRUE(has_note(st, "hydrostatic density below the still water"));

    const auto a = gen_text(d2, variant("CaseInitials_Def.xml", {{"<moverandom mkfluid=\"1\"", "<densitydepth mkfluid=\"0\" /><moverandom mkfluid=\"1\""}}));
    double ztop = -1;
    for (std::size_t i = 0; i < a.particles.size(); ++i)
        if (a.particles.type[i] == ParticleType::Fluid && a.particles.mk[i] == a.mkfluidfirst) ztop = std::max(ztop, a.particles.position(i).z());
    EXPECT_NEAR(ztop, 0.4, 1e-12);   // the top row (z = 0.02 ... 0.4; the bed takes z = 0)
    const auto& c = a.constants;
    for (std::size_t i = 0; i < a.particles.size(); ++i) {
        if (a.particles.type[i] != ParticleType::Fluid || a.particles.mk[i] != a.mkfluidfirst) continue;
        const double z = a.particles.position(i).z();
        EXPECT_NEAR(a.particles.rho[i], c.rhop0 * std::pow(1 + c.rhop0 * 9.81 * (ztop - z) / c.b, 1 / c.gamma), 1e-4) << i;
    }

    const std::string f = "CaseInitials_Def.xml";
    auto with = [&](const std::string& e) { return variant(f, {{"<moverandom mkfluid=\"1\"", e + "<moverandom mkfluid=\"1\""}}); };
    EXPECT_NE(error_of(with("<densitygradient mkfluid=\"0\"><pos1 x=\"0\" y=\"0\" z=\"0\" rhop=\"1000\" /></densitygradient>"))
                  .find("<pos2>"), std::string::npos);
    EXPECT_NE(error_of(with("<densitygradient mkfluid=\"0\"><pos1 x=\"0\" y=\"0\" z=\"0\" rhop=\"1000\" />"
                            "<pos2 x=\"0\" y=\"0\" z=\"0\" rhop=\"1001\" /></densitygradient>"))
                  .find("pos2 is the same point as pos1"), std::string::npos);
    EXPECT_NE(error_of(with("<densitydepth mkfluid=\"0\"><gamma value=\"0\" /></densitydepth>")).find("gamma must be positive"),
              std::string::npos);
    EXPECT_NE(error_of(with("<densitygradient mkfluid=\"0\"><pos1 x=\"0\" y=\"0\" z=\"0\" rhop=\"1000\" />"
                            "<pos2 x=\"0\" y=\"0\" z=\"0.01\" rhop=\"0\" /></densitygradient>"))
                  .find("rhop must be positive"), std::string::npos);
    EXPECT_NE(error_of(with("<densitygradient mkfluid=\"0\"><pos1 x=\"0\" y=\"0\" z=\"0\" rhop=\"1000\" />"
                            "<pos2 x=\"0\" y=\"0\" z=\"0.01\" rhop=\"900\" /></densitygradient>"))
                  .find("gives a density that is not positive"), std::string::npos);
}

// fillpoint / fillvoidpoint: GenCase's flood fill from a seed over the whole domain, bounded
// by what is drawn. CaseDambreakGiven_Def.xml's tank closed with a lid (1 m x 0.6 m, walls
// at dp 0.02 from each face outwards) holds 49 x 29 void points; each form fills exactly
// those, the same points as a fillbox over the tank, and the seed moves with the matrix.
TEST(GencaseDsphCompat, FillPointFloodsWhatTheDrawingEncloses) {
    const std::string tank = "<boxfill>bottom | left | right</boxfill>";
    const std::string column = "<setmkfluid mk=\"0\" />\n                    <drawbox>\n                        "
                               "<boxfill>solid</boxfill>\n                        <point x=\"0\" y=\"-1\" z=\"0\" />\n"
                               "                        <size x=\"0.3\" y=\"2\" z=\"0.3\" />\n                    </drawbox>";
    const std::string lid = "<boxfill>bottom | left | right | top</boxfill>";
    const std::string end = "<shapeout file=\"\" />";
    auto with_fill = [&](const std::string& fill) {
        return variant("CaseDambreakGiven_Def.xml", {{tank, lid}, {column, ""}, {end, "<setmkfluid mk=\"0\" />" + fill + end}});
    };
    auto fluid_points = [&](const std::string& xml) {
        surge::test::TempDir d;
        const surge::CaseModel m = gen_text(d, xml);
        std::vector<std::array<double, 3>> p;
        for (std::size_t i = 0; i < m.particles.size(); ++i)
            if (m.particles.type[i] == ParticleType::Fluid) {
                const Vec3 r = m.particles.position(i);
                p.push_back({r.x(), r.y(), r.z()});
            }
        std::sort(p.begin(), p.end());
        return p;
    };
    const auto by_point = fluid_points(with_fill("<fillpoint x=\"0.5\" y=\"0\" z=\"0.1\"><modefill>void</modefill></fillpoint>"));
    EXPECT_EQ(by_point.size(), std::size_t(49 * 29));
    // Closed, no warning; without the lid the flood runs over the walls to the domain's
    // limits, as in GenCase, and gencase warns on the fill's line.
    auto warnings_of = [&](const std::string& xml) {
        surge::test::TempDir d;
        surge::gencase::GenStats st;
        gen_text(d, xml, &st);
        return st.warnings;
    };
    const std::string fill = "<fillpoint x=\"0.5\" y=\"0\" z=\"0.1\"><modefill>void</modefill></fillpoint>";
    EXPECT_TRUE(warnings_of(with_fill(fill)).empty());
    const std::string open = variant("CaseDambreakGiven_Def.xml", {{column, ""}, {end, "<setmkfluid mk=\"0\" />" + fill + end}});
    const auto w = warnings_of(open);
    ASSERT_EQ(w.size(), 1u);
    EXPECT_NE(w[0].find(":" + std::to_string(surge::test::line_of(open, "<fillpoint")) + ": <fillpoint>: the fill reached the edge of the domain"),
              std::string::npos)
        << w[0];
    EXPECT_EQ(fluid_points(with_fill("<fillvoidpoint x=\"0.5\" y=\"0\" z=\"0.1\" />")), by_point);
    EXPECT_EQ(fluid_points(with_fill("<fillbox x=\"0.5\" y=\"0\" z=\"0.1\"><modefill>void</modefill><point x=\"0\" y=\"-1\" "
                                     "z=\"0\" /><size x=\"1\" y=\"2\" z=\"0.6\" /></fillbox>")),
              by_point);
    EXPECT_EQ(fluid_points(with_fill("<move x=\"0.4\" y=\"0\" z=\"0\" /><fillpoint x=\"0.1\" y=\"0\" z=\"0.1\"><modefill>void</modefill>"
                                     "</fillpoint><matrixreset />")),
              by_point);
    // A seed in the wall, another mode, GenCase's mkfluid attribute: refused on their line.
    const std::string in_wall = with_fill("<fillpoint x=\"1.0\" y=\"0\" z=\"0.1\"><modefill>void</modefill></fillpoint>");
    EXPECT_NE(error_of(in_wall).find(":" + std::to_string(surge::test::line_of(in_wall, "<fillpoint")) + ": <fillpoint>: empty fill"),
              std::string::npos)
        << error_of(in_wall);
    EXPECT_NE(error_of(with_fill("<fillpoint x=\"0.5\" y=\"0\" z=\"0.1\"><modefill>fluid</modefill></fillpoint>"))
                  .find("only <modefill>void</modefill>"),
              std::string::npos);
    EXPECT_NE(error_of(with_fill("<fillpoint x=\"0.5\" y=\"0\" z=\"0.1\" mkfluid=\"0\"><modefill>void</modefill></fillpoint>"))
                  .find("attribute mkfluid is not supported"),
              std::string::npos);
    EXPECT_NE(error_of(with_fill("<fillpoint x=\"0.5\" y=\"0\" z=\"0.1\" />")).find("missing <modefill>void</modefill>"),
              std::string::npos);
}
