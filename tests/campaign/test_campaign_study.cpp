// Study files (docs/campaign.md): what is read, and one clear FILE:LINE: <element>: error line
// for each kind of bad input.
#include "surge/campaign/plan.hpp"
#include "surge/campaign/study.hpp"
#include "surge/core/errors.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace fs = std::filesystem;
using surge::campaign::read_study;
using surge::test::TempDir;

namespace {

std::string base2d() { return surge::test::example("flume2d_coarse.xml").string(); }
std::string base3d() { return surge::test::example("flume3d_coarse.xml").string(); }

// The study's body lines (after <study>), each on its own line: line 1 is the XML
// declaration, line 2 <study>, so body line k is file line k + 2.
fs::path write_study(const TempDir& t, const std::string& body, const std::string& name = "s") {
    const fs::path p = t / "study.xml";
    surge::test::write_file(p, "<?xml version=\"1.0\"?>\n<study name=\"" + name + "\">\n" + body + "</study>\n");
    return p;
}

std::string good_body(const std::string& base) {
    return "<basecase file=\"" + base + "\"/>\n"
           "<slope toex=\"1.65\" toez=\"0\" gradient=\"0.1\"/>\n"
           "<boulder name=\"B111\" length=\"0.01\" width=\"0.01\" height=\"0.01\" density=\"2015\" kfric=\"0.6\"/>\n"
           "<positions ratios=\"0.95 1.0\"/>\n"
           "<scales values=\"1 20\"/>\n";
}

// The error read_study throws for body (empty when it throws none).
std::string error_of(const std::string& body) {
    TempDir t;
    const fs::path p = write_study(t, body);
    try {
        read_study(p);
    } catch (const surge::InputError& e) {
        const std::string what = e.what();
        const std::string prefix = p.string() + ":";
        EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
        return what.substr(prefix.size());  // "LINE: <element>: message"
    }
    return "";
}

}  // namespace

TEST(CampaignStudy, ReadsEveryEntry) {
    TempDir t;
    const fs::path p = write_study(t, good_body(base2d()) + "<run breaking_tmax=\"2.5\" boulder_tmax=\"4\" threads=\"2\"/>\n<dp value=\"0.005\"/>\n", "founding");
    const auto s = read_study(p);
    EXPECT_EQ(s.name, "founding");
    EXPECT_EQ(s.basecase, fs::path(base2d()).lexically_normal());
    EXPECT_EQ(s.basecase_dim, 2);
    EXPECT_EQ(s.gradient, 0.1);
    ASSERT_EQ(s.boulders.size(), 1u);
    EXPECT_EQ(s.boulders[0].density, 2015);
    EXPECT_EQ(s.boulders[0].restitution, -1);  // not given
    EXPECT_EQ(s.positions, (std::vector<double>{0.95, 1.0}));
    EXPECT_FALSE(s.use_offsets);
    EXPECT_EQ(s.scales, (std::vector<double>{1, 20}));
    EXPECT_EQ(s.breaking_tmax, 2.5);
    EXPECT_EQ(s.threads, 2);
    EXPECT_EQ(s.dp, 0.005);
    // 2 breaking cases, then 1 boulder x 2 positions, each at both scales in turn.
    const auto cases = surge::campaign::plan_cases(s);
    ASSERT_EQ(cases.size(), 6u);
    EXPECT_EQ(cases[0].id, "scale_1/breaking");
    EXPECT_EQ(cases[1].id, "scale_20/breaking");
    EXPECT_EQ(cases[2].id, "scale_1/B111_r0.95");
    EXPECT_EQ(cases[3].id, "scale_20/B111_r0.95");
    EXPECT_EQ(cases[4].id, "scale_1/B111_r1");
    EXPECT_EQ(cases[5].id, "scale_20/B111_r1");
}

TEST(CampaignStudy, BasecaseIsRelativeToTheStudyFile) {
    TempDir t;
    fs::create_directories(t / "sub");
    fs::copy_file(base2d(), t / "base.xml");
    surge::test::write_file(t / "sub" / "study.xml",
                            "<study name=\"r\">\n" + good_body("../base.xml") + "<report page=\"../results.md\"/>\n</study>\n");
    EXPECT_EQ(read_study(t / "sub" / "study.xml").basecase, (t / "base.xml").lexically_normal());
    EXPECT_EQ(read_study(t / "sub" / "study.xml").report_page, (t / "results.md").lexically_normal());
}

TEST(CampaignStudy, BadFilesGiveFileLineElement) {
    const std::string b = "<basecase file=\"" + base2d() + "\"/>\n";
    const std::string slope = "<slope toex=\"1.65\" toez=\"0\" gradient=\"0.1\"/>\n";
    const std::string boulder = "<boulder name=\"B111\" length=\"0.01\" width=\"0.01\" height=\"0.01\" density=\"2015\" kfric=\"0.6\"/>\n";
    const std::string rest = "<positions ratios=\"1\"/>\n<scales values=\"1\"/>\n";
    EXPECT_EQ(error_of(good_body(base2d()) + "<boulders/>\n"),
              "8: <boulders>: unknown element (expected basecase, breaking, slope, flume, boulder, positions, scales, run, dp, report or convergence)");
    EXPECT_EQ(error_of(b + slope + boulder + rest + "<report/>\n"),
              "8: <report>: missing attribute page (the results page to write, e.g. ../../docs/study.md)");
    EXPECT_EQ(error_of(b + slope + boulder + rest + "<report page=\"study.html\"/>\n"),
              "8: <report>: attribute page must name a Markdown file ending in .md (got study.html)");
    EXPECT_NE(error_of(b + slope + boulder + rest + "<report page=\"no/such/folder/study.md\"/>\n")
                  .find("8: <report>: the folder of page "),
              std::string::npos);
    EXPECT_EQ(error_of(slope + boulder + rest), "2: <study>: missing <basecase file=\"...\"/>");
    EXPECT_EQ(error_of("<basecase file=\"/nonexistent/base.xml\"/>\n" + slope + boulder + rest),
              "3: <basecase>: base case /nonexistent/base.xml does not exist");
    EXPECT_EQ(error_of(b + "<slope toex=\"1.65\" toez=\"0\" gradient=\"steep\"/>\n" + boulder + rest),
              "4: <slope>: attribute gradient=\"steep\" is not a number");
    EXPECT_EQ(error_of(b + "<slope toex=\"1.65\" toez=\"0\"/>\n" + boulder + rest), "4: <slope>: missing attribute gradient");
    EXPECT_EQ(error_of(b + slope + "<boulder name=\"B1\" length=\"-0.01\" width=\"0.01\" height=\"0.01\" density=\"2015\" kfric=\"0.6\"/>\n" + rest),
              "5: <boulder>: attribute length must be positive (got -0.01)");
    EXPECT_EQ(error_of(b + slope + boulder + boulder + rest), "6: <boulder>: boulder B111 is already defined at line 5");
    EXPECT_EQ(error_of(b + slope + "<boulder name=\"B 1\" length=\"1\" width=\"1\" height=\"1\" density=\"1\" kfric=\"1\"/>\n" + rest),
              "5: <boulder>: attribute name must be a non-empty name of letters, digits, '_', '-', '.' (got \"B 1\")");
    EXPECT_EQ(error_of(b + slope + "<boulder name=\"B1\" lenght=\"1\"/>\n" + rest),
              "5: <boulder>: unknown attribute lenght (expected name, length, width, height, density, kfric, restitution)");
    EXPECT_EQ(error_of(b + slope + boulder + "<positions ratios=\"1\" offsets=\"0\"/>\n<scales values=\"1\"/>\n"),
              "6: <positions>: give exactly one of ratios=\"...\" (X_B0 / X_b) or offsets=\"...\" (X_B0 - X_b, m)");
    EXPECT_EQ(error_of(b + slope + boulder + "<positions ratios=\"0.9 x\"/>\n<scales values=\"1\"/>\n"),
              "6: <positions>: attribute ratios: \"x\" is not a number");
    EXPECT_EQ(error_of(b + slope + boulder + "<positions ratios=\"1\"/>\n<scales values=\"1 0\"/>\n"),
              "7: <scales>: scales must be positive (got 0)");
    EXPECT_EQ(error_of(b + slope + boulder + "<positions ratios=\"1\"/>\n<scales values=\"20 20\"/>\n"),
              "7: <scales>: scale 20 listed twice");
    EXPECT_EQ(error_of(b + slope + boulder + rest + "<run threads=\"1.5\"/>\n"),
              "8: <run>: attribute threads must be a whole number >= 1");
    EXPECT_EQ(error_of(b + slope + boulder + "<positions ratios=\"1\" place=\"same\"/>\n<scales values=\"1\"/>\n"),
              "6: <positions>: attribute place must be own (each scale's X_b) or similar (S times the scale-1 position), got \"same\"");
    EXPECT_EQ(error_of(b + slope + boulder + "<positions ratios=\"1\" place=\"similar\"/>\n<scales values=\"20\"/>\n"),
              "6: <positions>: place=\"similar\" puts every scale's boulders at S times their scale-1 position: give scale 1 in <scales>");
    EXPECT_EQ(error_of(b + slope + boulder + rest + "<run boulder_tmax=\"6\" settle_tmax=\"5\"/>\n"),
              "8: <run>: attribute settle_tmax must be above boulder_tmax (got 5 <= 6)");
    EXPECT_EQ(error_of(b + b + slope + boulder + rest), "4: <basecase>: given twice (first at line 3)");
    EXPECT_EQ(error_of(b + slope + rest), "2: <study>: no <boulder .../>: nothing to study");
    EXPECT_EQ(error_of("<basecase file=\"" + base3d() + "\"/>\n" + slope + boulder + rest),
              "2: <study>: the base case is 3-D (definition pointmin.y != pointmax.y): give <flume ymid=\"...\"/>, "
              "the y of the flume's mid-plane where the boulders are centred");
    EXPECT_EQ(error_of(good_body(base2d())), "");
}

// <convergence>: the study again for some of its boulders, positions and scales, on a finer
// base case; each must be one of the study's.
TEST(CampaignStudy, ConvergenceIsASubsetOnAnotherBaseCase) {
    TempDir t;
    const std::string b211 = "<boulder name=\"B211\" length=\"0.02\" width=\"0.01\" height=\"0.01\" density=\"2015\" kfric=\"0.6\"/>\n";
    const std::string fine = surge::test::example("flume2d.xml").string();
    const auto s = read_study(write_study(t, good_body(base2d()) + b211 + "<convergence basecase=\"" + fine +
                                                 "\" boulders=\"B211\" positions=\"1.0\" scales=\"1\"/>\n"));
    ASSERT_TRUE(s.convergence);
    const auto& c = surge::campaign::study_part(s, "convergence");
    EXPECT_EQ(c.basecase, fs::path(fine).lexically_normal());
    EXPECT_EQ(c.name, s.name + "_convergence");
    ASSERT_EQ(c.boulders.size(), 1u);
    EXPECT_EQ(c.boulders[0].name, "B211");
    EXPECT_EQ(c.positions, (std::vector<double>{1.0}));
    EXPECT_EQ(c.scales, (std::vector<double>{1}));
    EXPECT_FALSE(c.convergence);
    const auto cases = surge::campaign::plan_cases(c);
    ASSERT_EQ(cases.size(), 2u);
    EXPECT_EQ(cases[1].id, "scale_1/B211_r1");
    EXPECT_EQ(&surge::campaign::study_part(s, ""), &s);
    EXPECT_THROW(surge::campaign::study_part(read_study(write_study(t, good_body(base2d()))), "convergence"),
                 surge::InputError);
    const std::string head = good_body(base2d()) + "<convergence basecase=\"" + fine + "\" ";
    EXPECT_EQ(error_of(head + "boulders=\"B112\" positions=\"1\" scales=\"1\"/>\n"),
              "8: <convergence>: boulders: B112 is not one of the study's boulders (B111)");
    EXPECT_EQ(error_of(head + "boulders=\"B111\" positions=\"1.05\" scales=\"1\"/>\n"),
              "8: <convergence>: positions: 1.05 is not one of the study's ratios");
    EXPECT_EQ(error_of(head + "boulders=\"B111\" positions=\"1\" scales=\"10\"/>\n"),
              "8: <convergence>: scales: 10 is not one of the study's scales");
    EXPECT_EQ(error_of(head + "boulders=\"B111\" positions=\"1\"/>\n"), "8: <convergence>: missing attribute scales");
    EXPECT_EQ(error_of(good_body(base2d()) + "<convergence boulders=\"B111\" positions=\"1\" scales=\"1\"/>\n"),
              "8: <convergence>: missing attribute basecase (the finer base case)");
    EXPECT_EQ(error_of(good_body(base2d()) + "<convergence basecase=\"" + base3d() +
                       "\" boulders=\"B111\" positions=\"1\" scales=\"1\"/>\n"),
              "8: <convergence>: base case " + fs::path(base3d()).lexically_normal().string() + " is 3-D, the study's is 2-D");
}

TEST(CampaignStudy, MalformedXmlNamesTheLine) {
    TempDir t;
    surge::test::write_file(t / "study.xml", "<study name=\"x\">\n<basecase file=\"a.xml\">\n</study>\n");
    try {
        read_study(t / "study.xml");
        FAIL() << "no error";
    } catch (const surge::InputError& e) {
        EXPECT_EQ(e.file(), (t / "study.xml").string());
        EXPECT_GT(e.line(), 0);
        EXPECT_NE(std::string(e.what()).find("malformed XML"), std::string::npos) << e.what();
    }
}

// In 2-D a case is per metre of width: B121 (1 x 2 x 1 cm) is B111 again. The study says so.
TEST(CampaignStudy, WarnsOfBouldersDifferingOnlyInWidthIn2D) {
    TempDir t;
    const std::string b121 = "<boulder name=\"B121\" length=\"0.01\" width=\"0.02\" height=\"0.01\" density=\"2015\" kfric=\"0.6\"/>\n";
    const auto s2 = read_study(write_study(t, good_body(base2d()) + b121));
    ASSERT_EQ(s2.warnings.size(), 1u);
    EXPECT_NE(s2.warnings[0].find(":8: <boulder>: warning: 2-D study: B121 differs from B111 only in width W"),
              std::string::npos) << s2.warnings[0];
    EXPECT_NE(s2.warnings[0].find("its cases are not run, their rows are B111's"), std::string::npos) << s2.warnings[0];
    EXPECT_EQ(s2.boulders[1].width_twin_of, 0);
    EXPECT_EQ(s2.boulders[0].width_twin_of, -1);
    // Its cases copy B111's (the same scale and position).
    const auto cases = surge::campaign::plan_cases(s2);
    EXPECT_EQ(cases.back().id, "scale_20/B121_r1");
    EXPECT_EQ(cases.back().twin_of, "scale_20/B111_r1");
    // B112 (taller) is a different boulder in 2-D too: no warning.
    const std::string b112 = "<boulder name=\"B112\" length=\"0.01\" width=\"0.01\" height=\"0.02\" density=\"2015\" kfric=\"0.6\"/>\n";
    EXPECT_TRUE(read_study(write_study(t, good_body(base2d()) + b112)).warnings.empty());
    // In 3-D the width matters: no warning (X_b from the 2-D flume).
    const std::string breaking2d = "<breaking basecase=\"" + base2d() + "\"/>\n";
    const auto s3 = read_study(write_study(t, good_body(base3d()) + "<flume ymid=\"0.05\"/>\n" + breaking2d + b121));
    EXPECT_EQ(s3.basecase_dim, 3);
    EXPECT_EQ(s3.breaking_basecase, fs::path(base2d()).lexically_normal());
    EXPECT_TRUE(s3.warnings.empty()) << s3.warnings[0];
    EXPECT_EQ(s3.boulders[1].width_twin_of, -1);
    // Without <breaking>: surge post breaking is 2-D only, the study says so.
    const auto s3b = read_study(write_study(t, good_body(base3d()) + "<flume ymid=\"0.05\"/>\n"));
    ASSERT_EQ(s3b.warnings.size(), 1u);
    EXPECT_NE(s3b.warnings[0].find("warning: 3-D base case without <breaking basecase"), std::string::npos) << s3b.warnings[0];
}

TEST(CampaignStudy, ExampleStudiesRead) {
    for (const char* f : {"founding2d.xml", "founding2d_dp2.5.xml", "founding3d.xml", "coarse.xml"}) {
        const auto s = read_study(surge::test::source_dir() / "examples" / "study" / f);
        EXPECT_FALSE(s.boulders.empty()) << f;
        EXPECT_EQ(s.scales, (std::vector<double>{1, 20})) << f;
    }
    // The study of docs/study.md: its page, B121 as B111's twin, the convergence subset at the
    // study's own dp 1.25 mm.
    const auto s = read_study(surge::test::source_dir() / "examples" / "study" / "founding2d_dp2.5.xml");
    EXPECT_EQ(s.report_page, (surge::test::source_dir() / "docs" / "study.md").lexically_normal());
    ASSERT_EQ(s.boulders.size(), 4u);
    EXPECT_EQ(s.boulders[3].name, "B121");
    EXPECT_EQ(s.boulders[3].width_twin_of, 0);
    ASSERT_TRUE(s.convergence);
    EXPECT_EQ(s.convergence->basecase.filename(), "flume2d.xml");
    EXPECT_EQ(s.convergence->boulders.size(), 2u);
    EXPECT_EQ(s.settle_tmax, 10);
    EXPECT_TRUE(s.place_similar);
}
