// The case files a campaign writes: the base case without its floating bodies, and one
// boulder resting on the slope, checked against the hand-placed B111 of the examples and
// against the geometry (bottom-face centre on the slope surface, dp/2 out along the normal).
#include "surge/campaign/case_xml.hpp"
#include "surge/core/errors.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using namespace surge::campaign;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

namespace {

XMLElement* at(XMLDocument& d, std::initializer_list<const char*> path) {
    XMLElement* e = d.RootElement();
    for (const char* n : path) e = e ? e->FirstChildElement(n) : nullptr;
    return e;
}

void load(XMLDocument& d, const std::string& example) {
    ASSERT_EQ(d.LoadFile(surge::test::example(example).c_str()), tinyxml2::XML_SUCCESS) << example;
}

int count(XMLElement* parent, const char* name) {
    int n = 0;
    for (XMLElement* e = parent->FirstChildElement(name); e; e = e->NextSiblingElement(name)) ++n;
    return n;
}

// The mainlist's first element called name with attribute mk (or any, mk < 0).
XMLElement* find(XMLElement* ml, const char* name, int mk = -1) {
    for (XMLElement* e = ml->FirstChildElement(name); e; e = e->NextSiblingElement(name))
        if (mk < 0 || e->IntAttribute("mk", -1) == mk) return e;
    return nullptr;
}

Boulder b111() {
    Boulder b;
    b.name = "B111";
    b.length = b.width = b.height = 0.01;
    b.density = 2015;
    b.kfric = 0.6;
    return b;
}

// flume2d_coarse.xml's slope: 1:10 from x = 1.65 m (examples' comments), dp 2.5 mm.
Placement founding(double scale, int dim, double dp) {
    Placement p;
    p.boulder = b111();
    p.scale = scale;
    p.xb0 = 2.0 * scale;
    p.toex = 1.65 * scale;
    p.toez = 0;
    p.gradient = 0.1;
    p.dim = dim;
    p.ymid = 0.05 * scale;
    p.dp = dp;
    return p;
}

}  // namespace

// The examples give B111 with 9 significant digits: the pose must agree to their last digit.
TEST(CampaignCaseXml, PoseReproducesTheExamplesB111) {
    const BoxPose p2 = boulder_pose(founding(1, 2, 0.0025));  // flume2d_coarse.xml
    EXPECT_NEAR(p2.move[0], 1.99987562, 5e-9);
    EXPECT_EQ(p2.move[1], 0.0);
    EXPECT_NEAR(p2.move[2], 0.0362437965, 5e-10);
    EXPECT_NEAR(p2.angle_deg, -5.71059314, 5e-9);
    EXPECT_NEAR(p2.mass, 0.2015, 1e-12);  // 2015 kg/m^3 x (1 cm)^2 per metre of width
    EXPECT_EQ(p2.point[1], -1.0);         // 2-D: across the y = 0 plane, as drawn there
    const BoxPose p3 = boulder_pose(founding(1, 3, 0.00125));  // flume3d.xml
    EXPECT_NEAR(p3.move[0], 1.99993781, 5e-9);
    EXPECT_NEAR(p3.move[1], 0.05, 1e-15);
    EXPECT_NEAR(p3.move[2], 0.0356218982, 5e-10);
    EXPECT_NEAR(p3.mass, 0.002015, 1e-14);  // (1 cm)^3
    EXPECT_NEAR(p3.point[1], -0.005, 1e-15);
    EXPECT_NEAR(p3.size[1], 0.01, 1e-15);
}

// At scale S: lengths x S, mass x S^2 (2-D, per metre) or x S^3; the bottom-face centre
// stays on the scaled slope and the box sits dp/2 out along the normal whatever dp is.
TEST(CampaignCaseXml, PoseAtScale20) {
    for (int dim : {2, 3}) {
        const double S = 20, dp = 0.0025 * S;
        const Placement pl = founding(S, dim, dp);
        const BoxPose p = boulder_pose(pl);
        const double th = std::atan(0.1);
        const double bx = p.move[0] + 0.5 * dp * std::sin(th), bz = p.move[2] - 0.5 * dp * std::cos(th);
        EXPECT_NEAR(bx, 40.0, 1e-12);
        EXPECT_NEAR(bz, 0.1 * (bx - 33.0), 1e-12);  // on z = toez + g (x - toex)
        EXPECT_NEAR(p.size[0], 0.2, 1e-15);
        EXPECT_NEAR(p.size[2], 0.2, 1e-15);
        EXPECT_NEAR(p.mass, dim == 2 ? 0.2015 * S * S : 0.002015 * S * S * S, 1e-9);
        if (dim == 3) {
            EXPECT_NEAR(p.move[1], 1.0, 1e-15);
        }
    }
}

TEST(CampaignCaseXml, StripRemovesEveryTraceOfTheBody) {
    XMLDocument d;
    load(d, "flume2d_coarse.xml");
    EXPECT_EQ(strip_floating_bodies(d, "flume2d_coarse.xml"), std::vector<int>{20});
    XMLElement* ml = at(d, {"casedef", "geometry", "commands", "mainlist"});
    EXPECT_EQ(find(ml, "setmkbound", 20), nullptr);
    EXPECT_EQ(count(ml, "drawbox"), 2);  // walls and piston left, the boulder's gone
    EXPECT_EQ(count(ml, "drawprism"), 1);
    EXPECT_NE(find(ml, "setmkbound", 10), nullptr);
    EXPECT_EQ(at(d, {"casedef", "floatings"}), nullptr);
    XMLElement* chrono = at(d, {"execution", "special", "chrono"});
    ASSERT_NE(chrono, nullptr);
    EXPECT_EQ(chrono->FirstChildElement("bodyfloating"), nullptr);
    EXPECT_NE(chrono->FirstChildElement("bodyfixed"), nullptr);
    // Same drawing commands as the hand-made flume2d_coarse_noboulder.xml.
    XMLDocument ref;
    load(ref, "flume2d_coarse_noboulder.xml");
    XMLElement* rml = at(ref, {"casedef", "geometry", "commands", "mainlist"});
    for (const char* n : {"drawbox", "drawprism", "setmkbound", "fillbox"}) EXPECT_EQ(count(ml, n), count(rml, n)) << n;
    // A case without bodies is left as it is.
    EXPECT_TRUE(strip_floating_bodies(ref, "noboulder").empty());
}

TEST(CampaignCaseXml, AddBoulderWritesGeometryFloatingPropertyChrono) {
    XMLDocument d;
    load(d, "flume2d_coarse.xml");
    const auto freed = strip_floating_bodies(d, "flume2d_coarse.xml");
    Placement p = founding(1, 2, case_dp(d, "x"));
    p.boulder.name = "B112";
    p.boulder.height = 0.02;
    p.boulder.restitution = 0.3;
    EXPECT_EQ(add_boulder(d, "flume2d_coarse.xml", p, freed), 20);
    XMLElement* ml = at(d, {"casedef", "geometry", "commands", "mainlist"});
    // The box comes before the fluid fill (which must leave its volume out), under its mk.
    bool seen_box = false, box_before_fluid = false;
    for (XMLElement* e = ml->FirstChildElement(); e; e = e->NextSiblingElement()) {
        const std::string n = e->Name();
        if (n == "setmkbound" && e->IntAttribute("mk") == 20) seen_box = true;
        if (n == "setmkfluid") box_before_fluid = seen_box;
    }
    EXPECT_TRUE(box_before_fluid);
    XMLElement* mk = find(ml, "setmkbound", 20);
    ASSERT_NE(mk, nullptr);
    XMLElement* move = mk->NextSiblingElement("move");
    XMLElement* rot = mk->NextSiblingElement("rotate");
    XMLElement* box = mk->NextSiblingElement("drawbox");
    ASSERT_TRUE(move && rot && box);
    EXPECT_NEAR(move->DoubleAttribute("x"), 1.99987562, 5e-9);
    EXPECT_NEAR(move->DoubleAttribute("z"), 0.0362437965, 5e-10);
    EXPECT_NEAR(rot->DoubleAttribute("ang"), -5.71059314, 5e-9);
    EXPECT_EQ(rot->DoubleAttribute("y"), 1.0);
    EXPECT_NEAR(box->FirstChildElement("size")->DoubleAttribute("z"), 0.02, 1e-15);
    EXPECT_NEAR(box->FirstChildElement("point")->DoubleAttribute("x"), -0.005, 1e-15);
    EXPECT_STREQ(box->FirstChildElement("boxfill")->GetText(), "solid");
    // The transform is undone before the fill (gencase refuses a fillbox under a move).
    EXPECT_NE(box->NextSiblingElement("matrixload"), nullptr);
    XMLElement* fl = at(d, {"casedef", "floatings", "floating"});
    ASSERT_NE(fl, nullptr);
    EXPECT_EQ(fl->IntAttribute("mkbound"), 20);
    EXPECT_STREQ(fl->Attribute("property"), "boulder_B112");
    EXPECT_NEAR(fl->FirstChildElement("massbody")->DoubleAttribute("value"), 2015 * 0.01 * 0.02, 1e-12);
    bool prop_ok = false;
    for (XMLElement* e = at(d, {"casedef", "properties", "property"}); e; e = e->NextSiblingElement("property"))
        if (std::string(e->Attribute("name")) == "boulder_B112")
            prop_ok = e->DoubleAttribute("Kfric") == 0.6 && e->DoubleAttribute("Restitution_Coefficient") == 0.3;
    EXPECT_TRUE(prop_ok);
    XMLElement* bf = at(d, {"execution", "special", "chrono", "bodyfloating"});
    ASSERT_NE(bf, nullptr);
    EXPECT_EQ(bf->IntAttribute("mkbound"), 20);
    EXPECT_STREQ(bf->Attribute("id"), "B112");
}

// A boulder that would hang over the toe is refused (it would sit on the flat bed, not the slope).
TEST(CampaignCaseXml, RefusesABoulderOffTheSlope) {
    XMLDocument d;
    load(d, "flume2d_coarse.xml");
    const auto freed = strip_floating_bodies(d, "flume2d_coarse.xml");
    Placement p = founding(1, 2, 0.0025);
    p.xb0 = 1.652;  // half the 1 cm box before the toe at 1.65
    EXPECT_THROW(add_boulder(d, "f.xml", p, freed), surge::RunError);
}

// gencase accepts what add_boulder writes, and puts the body where it was asked to.
TEST(CampaignCaseXml, GencaseBuildsTheGeneratedCase) {
    surge::test::TempDir t;
    XMLDocument d;
    load(d, "flume2d_coarse.xml");
    const auto freed = strip_floating_bodies(d, "flume2d_coarse.xml");
    Placement p = founding(1, 2, case_dp(d, "x"));
    p.xb0 = 2.3;
    add_boulder(d, "flume2d_coarse.xml", p, freed);
    ASSERT_EQ(d.SaveFile((t / "case.xml").c_str()), tinyxml2::XML_SUCCESS);
    const auto r = surge::test::run_surge("gencase " + (t / "case.xml").string() + " " + (t / "case").string() + " --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(t / "case" / "case_summary.json");
    const auto j = nlohmann::json::parse(in);
    ASSERT_EQ(j["floatings"].size(), 1u) << j.dump();
    const auto& body = j["floatings"][0];
    EXPECT_EQ(body["mkbound"].get<int>(), 20);
    EXPECT_NEAR(body["mass"].get<double>(), 0.2015, 1e-12);
    // Centre: bottom-face centre on the slope, dp/2 + H/2 out along the normal; the particles
    // of a rotated box on the fixed lattice put its centre within dp/2 of that.
    const double th = std::atan(0.1), out = 0.5 * p.dp + 0.005;
    const double cx = 2.3 - out * std::sin(th), cz = 0.1 * (2.3 - 1.65) + out * std::cos(th);
    EXPECT_NEAR(body["center"][0].get<double>(), cx, 0.5 * p.dp);
    EXPECT_NEAR(body["center"][2].get<double>(), cz, 0.5 * p.dp);
}
