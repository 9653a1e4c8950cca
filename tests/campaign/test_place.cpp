// `surge place`: a box body moved onto the slope at a given x or distance along it.
//  - Placed at x = 2.0 m, B111 of flume2d_coarse.xml gets the move/rotate the example was
//    written with by hand (bottom-face centre on the slope, dp/2 out along its normal), and
//    gencase makes the very same particles.
//  - --along S is x = toe + S cos(atan(gradient)).
//  - Bad requests are one-line errors naming the option or the XML element.
#include "surge/campaign/place.hpp"
#include "surge/core/case_file.hpp"
#include "surge/core/errors.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace surge;
namespace fs = std::filesystem;

namespace {
std::string q(const fs::path& p) { return "'" + p.string() + "'"; }
const std::string kFlume = "flume2d_coarse.xml";
}  // namespace

TEST(Place, AtTheExamplesXReproducesItsHandPlacedBoulder) {
    test::TempDir t;
    const auto r = test::run_surge("place " + q(test::example(kFlume)) + " --mkbound 20 --slope 1.65,0,0.1 --x 2.0 -o " +
                                   q(t / "placed.xml"));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // The example's own values (examples/flume2d_coarse.xml), to their 9 printed digits.
    EXPECT_NE(r.output.find("move (1.99987562"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(", 0, 0.036243796"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("rotate -5.71059314"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("0.351746 m along the slope"), std::string::npos) << r.output;
    for (const fs::path& xml : {test::example(kFlume), t / "placed.xml"}) {
        const auto g = test::run_surge("gencase " + q(xml) + " " + q(t / xml.stem()) + " --quiet");
        ASSERT_EQ(g.exit_code, 0) << g.output;
    }
    const CaseModel a = read_case_file((t / "flume2d_coarse" / "case.h5").string());
    const CaseModel b = read_case_file((t / "placed" / "case.h5").string());
    ASSERT_EQ(a.particles.size(), b.particles.size());
    EXPECT_EQ(a.particles.pos, b.particles.pos);
    EXPECT_EQ(a.particles.mk, b.particles.mk);
    ASSERT_EQ(b.floatings.size(), 1u);
    EXPECT_EQ(b.floatings[0].name, "B111");
    EXPECT_EQ(a.floatings[0].particle_count, b.floatings[0].particle_count);
}

TEST(Place, AlongTheSlopeIsTheToePlusSCosTheta) {
    test::TempDir t;
    const double s = 0.4, x = 1.65 + s * std::cos(std::atan(0.1));
    campaign::PlaceRequest r;
    r.mkbound = 20;
    r.toex = 1.65;
    r.gradient = 0.1;
    r.along = s;
    const campaign::PlaceResult p = campaign::place_body_file(test::example(kFlume).string(), (t / "a.xml").string(), r);
    EXPECT_NEAR(p.x, x, 1e-12);
    EXPECT_NEAR(p.along, s, 1e-12);
    EXPECT_NEAR(p.length, 0.01, 1e-15);
    EXPECT_NEAR(p.height, 0.01, 1e-15);
    // dp/2 = 1.25 mm out along the normal (-sin, cos) from the slope surface at x.
    const double th = std::atan(0.1);
    EXPECT_NEAR(p.pose.move[0], x - 0.00125 * std::sin(th), 1e-12);
    EXPECT_NEAR(p.pose.move[2], 0.1 * (x - 1.65) + 0.00125 * std::cos(th), 1e-12);
    // The written case has the box once, between matrixsave and matrixload.
    tinyxml2::XMLDocument d;
    ASSERT_EQ(d.LoadFile((t / "a.xml").c_str()), tinyxml2::XML_SUCCESS);
    auto* ml = d.RootElement()->FirstChildElement("casedef")->FirstChildElement("geometry")
                   ->FirstChildElement("commands")->FirstChildElement("mainlist");
    int boxes = 0;
    for (auto* e = ml->FirstChildElement("drawbox"); e; e = e->NextSiblingElement("drawbox")) ++boxes;
    EXPECT_EQ(boxes, 3);   // walls, piston and the boulder's new box (the old one is gone)
}

TEST(Place, BadRequestsAreOneLineErrors) {
    test::TempDir t;
    const std::string base = "place " + q(test::example(kFlume)) + " -o " + q(t / "o.xml") + " ";
    struct Case {
        std::string args, expect;
    };
    for (const Case& c : {Case{"--mkbound 99 --slope 1.65,0,0.1 --x 2", "no <floating> with mkbound 99"},
                          Case{"--mkbound 20 --slope 1.65,0,0.1", "give exactly one of --x X and --along S"},
                          Case{"--mkbound 20 --slope 1.65,0,0.1 --x 2 --along 0.3", "--x excludes --along"},
                          Case{"--mkbound 20 --slope 1.65,0,0.1 --x 1.652", "would hang over the slope's toe (x = 1.65 m)"},
                          Case{"--mkbound 20 --slope 1.65,0.1 --x 2", "--slope: '1.65,0.1': expected TOEX,TOEZ,GRADIENT"},
                          Case{"--mkbound 20 --slope 1.65,0,0 --x 2", "--slope: the gradient must not be 0"},
                          Case{"--mkbound 10 --slope 1.65,0,0.1 --x 2", "no <floating> with mkbound 10"}}) {
        const auto r = test::run_surge(base + c.args);
        EXPECT_NE(r.exit_code, 0) << c.args;
        EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << ": " << r.output;
        EXPECT_LE(std::count(r.output.begin(), r.output.end(), '\n'), 2) << r.output;
        EXPECT_FALSE(fs::exists(t / "o.xml")) << c.args;
    }
}
