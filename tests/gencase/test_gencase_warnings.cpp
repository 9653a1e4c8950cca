// Issue 15: gencase warns about a case that is legal but evidently not what was meant.
//  - A fill that leaves enclosed void regions of its box cut off from the seed (water a
//    case evidently meant to fill): a wall splitting a tank, or the founding flume's boulder
//    moved 5 cm up the slope (`surge place`), whose top then reaches the still-water level
//    and cuts off the water shoreward of it.
//  - A floating body denser than water whose top is above the water beside it.
// Nothing is reported for the examples as they are: the slope's void interior is inside a
// solid, and B111 at x = 2.0 m has 2.5 mm of water over its top particle.
#include "surge/gencase/gencase.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace surge;
namespace fs = std::filesystem;

namespace {
std::size_t fluid_of(const CaseModel& m) {
    std::size_t n = 0;
    for (const auto& i : m.mks)
        if (i.type == ParticleType::Fluid) n += i.count;
    return n;
}
bool any_has(const std::vector<std::string>& w, const std::string& text) {
    return std::any_of(w.begin(), w.end(), [&](const std::string& s) { return s.find(text) != std::string::npos; });
}
std::string joined(const std::vector<std::string>& w) {
    std::string s;
    for (const auto& x : w) s += x + "\n";
    return s;
}

// A 1 m x 0.5 m tank (dp 1 cm) with water 0.2 m deep seeded at x = 0.25; `divider` puts a
// solid wall from x = 0.5 to 0.52 m up to z = 0.3 m between the seed and the right half.
std::string tank_xml(bool divider) {
    std::string d = divider ? R"(<setmkbound mk="1" /><drawbox><boxfill>solid</boxfill>
        <point x="0.5" y="-1" z="0" /><size x="0.02" y="2" z="0.3" /></drawbox>)" : "";
    return R"(<?xml version="1.0" encoding="UTF-8" ?>
<case><casedef>
  <constantsdef><gravity x="0" y="0" z="-9.81" /><rhop0 value="1000" /><hswl value="0" auto="true" />
    <gamma value="7" /><speedsystem value="0" auto="true" /><coefsound value="20" />
    <speedsound value="0" auto="true" /><coefh value="1.2" /><cflnumber value="0.2" /></constantsdef>
  <mkconfig boundcount="240" fluidcount="9" />
  <geometry><definition dp="0.01"><pointmin x="-0.05" y="0" z="-0.05" /><pointmax x="1.05" y="0" z="0.55" /></definition>
    <commands><mainlist>
      <setmkbound mk="0" /><drawbox><boxfill>bottom | left | right</boxfill>
        <point x="0" y="-1" z="0" /><size x="1" y="2" z="0.5" /></drawbox>
      )" + d + R"(
      <setmkfluid mk="0" /><fillbox x="0.25" y="0" z="0.1"><modefill>void</modefill>
        <point x="0" y="-1" z="0" /><size x="1" y="2" z="0.2" /></fillbox>
    </mainlist></commands></geometry>
</casedef>
<execution><parameters><parameter key="TimeMax" value="1" /><parameter key="TimeOut" value="0.1" /></parameters></execution>
</case>
)";
}
}  // namespace

TEST(GencaseWarnings, AWallCuttingTheFillBoxLeavesDryWaterAndIsReported) {
    test::TempDir dir;
    for (bool divider : {false, true}) {
        test::write_file(dir / "tank.xml", tank_xml(divider));
        gencase::GenStats st;
        const CaseModel m = gencase::generate_case((dir / "tank.xml").string(), {}, &st);
        if (!divider) {
            EXPECT_FALSE(any_has(st.warnings, "cut off from the seed")) << joined(st.warnings);
            continue;
        }
        // Right of the divider: x from 0.53 to 0.99 (the wall's inner layer is at x = 1),
        // z from 0.01 to 0.2: 47 x 20 lattice points, cut off and dry.
        ASSERT_TRUE(any_has(st.warnings, "tank.xml:")) << joined(st.warnings);
        EXPECT_TRUE(any_has(st.warnings, ": <fillbox>: 940 void lattice points inside the fill box (1 region) "
                                         "are cut off from the seed and stay dry"))
            << joined(st.warnings);
        EXPECT_TRUE(any_has(st.warnings, "spans x 0.5300 to 0.9900, z 0.0100 to 0.2000 m")) << joined(st.warnings);
        EXPECT_EQ(fluid_of(m), 49u * 20u);   // x 0.01..0.49 left of the divider
    }
}

TEST(GencaseWarnings, ExamplesAsTheyAreGiveNoFillOrSurfaceWarning) {
    for (const char* name : {"flume2d_coarse.xml", "floating_box2d_coarse.xml", "boulder_slope2d.xml"}) {
        gencase::GenStats st;
        gencase::generate_case(test::example(name).string(), {}, &st);
        EXPECT_FALSE(any_has(st.warnings, "cut off from the seed")) << name << ":\n" << joined(st.warnings);
        EXPECT_FALSE(any_has(st.warnings, "pierces the free surface")) << name << ":\n" << joined(st.warnings);
    }
}

TEST(GencaseWarnings, BoulderMovedFiveCentimetresUpTheSlopeIsReported) {
    test::TempDir dir;
    // B111 sits at x = 2.0 m, 0.35/cos(atan 0.1) = 0.351746 m along the slope from its toe.
    const auto r = test::run_surge("place '" + test::example("flume2d_coarse.xml").string() +
                                   "' --mkbound 20 --slope 1.65,0,0.1 --along 0.401746 -o '" +
                                   (dir / "moved.xml").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    gencase::GenStats before, after;
    const CaseModel a = gencase::generate_case(test::example("flume2d_coarse.xml").string(), {}, &before);
    const CaseModel b = gencase::generate_case((dir / "moved.xml").string(), {}, &after);
    EXPECT_EQ(fluid_of(a), 10944u);
    EXPECT_LT(fluid_of(b), fluid_of(a));
    std::cout << "fluid " << fluid_of(a) << " -> " << fluid_of(b) << "\n" << joined(after.warnings);
    EXPECT_TRUE(any_has(after.warnings, "moved.xml:")) << joined(after.warnings);
    EXPECT_TRUE(any_has(after.warnings, "are cut off from the seed and stay dry")) << joined(after.warnings);
    EXPECT_TRUE(any_has(after.warnings, "floating body mkbound 20 (B111) pierces the free surface"))
        << joined(after.warnings);
    // The summary and --quiet runs carry the warnings too.
    const auto g = test::run_surge("gencase '" + (dir / "moved.xml").string() + "' '" + (dir / "c").string() + "' --quiet");
    EXPECT_EQ(g.exit_code, 0) << g.output;
    EXPECT_NE(g.output.find("surge gencase: warning: floating body mkbound 20 (B111) pierces"), std::string::npos)
        << g.output;
}
