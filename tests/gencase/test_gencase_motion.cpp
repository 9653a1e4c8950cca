// Reading casedef/motion's other DualSPHysics objreal kinds (issue 16): mvrotace, mvcir,
// mvcirace, mvrotsinu, mvcirsinu and the file motions mvrectfile (and its older names
// mvfile, mvpredef), mvrotfile, mvrotadvfile and mvpathfile, whose rows gencase stores in the
// case. Units as the
// XML gives them (anglesunits), velini / phase left out, and one error per bad input.
#include "surge/core/errors.hpp"
#include "surge/gencase/gencase.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {
using surge::MotionSegment;
using surge::Vec3;

// A 2-D tank with a small moving box (mkbound 4) and the given <motion> body.
std::string with_motion(const std::string& objreal) {
    return R"(<?xml version="1.0" ?>
<case><casedef>
  <constantsdef />
  <mkconfig boundcount="240" fluidcount="9" />
  <geometry>
    <definition dp="0.02"><pointmin x="-0.1" y="0" z="-0.1" /><pointmax x="1.1" y="0" z="1.1" /></definition>
    <commands><mainlist>
      <setmkbound mk="0" />
      <drawbox><boxfill>bottom | left | right</boxfill><point x="0" y="-1" z="0" /><size x="1" y="2" z="1" /></drawbox>
      <setmkbound mk="4" />
      <drawbox><boxfill>solid</boxfill><point x="0.5" y="-1" z="0.5" /><size x="0.1" y="2" z="0.1" /></drawbox>
      <setmkfluid mk="0" />
      <fillbox x="0.3" y="0" z="0.1"><modefill>void</modefill><point x="0" y="-1" z="0" /><size x="1" y="2" z="0.3" /></fillbox>
    </mainlist></commands>
  </geometry>
  <motion><objreal ref="4">
)" + objreal + R"(
  </objreal></motion>
</casedef>
<execution><parameters><parameter key="TimeMax" value="1" /></parameters></execution>
</case>
)";
}

std::vector<MotionSegment> segments(const surge::test::TempDir& d, const std::string& objreal) {
    surge::test::write_file(d / "c_Def.xml", with_motion(objreal));
    const auto m = surge::gencase::generate_case((d / "c_Def.xml").string(), {});
    EXPECT_EQ(m.motions.size(), 1u);
    return m.motions.empty() ? std::vector<MotionSegment>{} : m.motions[0].segments;
}

// The one-line message gencase stops with, or "no error".
std::string error_of(const surge::test::TempDir& d, const std::string& objreal) {
    try {
        segments(d, objreal);
    } catch (const surge::InputError& e) {
        return e.what();
    }
    return "no error";
}

constexpr double kPi = 3.14159265358979323846;
}  // namespace

TEST(GencaseMotion, RotationsAndCirclesInTheirAnglesUnits) {
    surge::test::TempDir d;
    const auto s = segments(d, R"(
    <mvrotace id="1" duration="1" next="2" anglesunits="degrees">
      <ace ang="90" /><velini ang="180" /><axisp1 x="0" y="0" z="0" /><axisp2 x="0" y="1" z="0" />
    </mvrotace>
    <mvrotace id="2" duration="1" anglesunits="radians">
      <ace ang="1.5707963267948966" /><axisp1 x="0" y="0" z="0" /><axisp2 x="0" y="1" z="0" />
    </mvrotace>
    <mvcir id="3" duration="1" anglesunits="radians">
      <vel ang="3.141592653589793" /><ref x="0.55" y="0" z="0.55" /><axisp1 x="0.5" y="0" z="0.5" /><axisp2 x="0.5" y="1" z="0.5" />
    </mvcir>
    <mvcirace id="4" duration="1">
      <ace ang="-30" /><ref x="0.55" y="0" z="0.55" /><axisp1 x="0.5" y="0" z="0.5" /><axisp2 x="0.5" y="1" z="0.5" />
    </mvcirace>
    <mvrotsinu id="5" duration="1" anglesunits="degrees">
      <freq v="1.5" /><ampl v="30" /><phase v="90" /><axisp1 x="0" y="0" z="0" /><axisp2 x="0" y="1" z="0" />
    </mvrotsinu>
    <mvcirsinu id="6" duration="1" anglesunits="radians">
      <freq v="0.5" /><ampl v="0.5" /><ref x="1" y="0" z="1" /><axisp1 x="0" y="0" z="0" /><axisp2 x="0" y="1" z="0" />
    </mvcirsinu>)");
    ASSERT_EQ(s.size(), 6u);
    EXPECT_EQ(s[0].kind, "mvrotace");
    EXPECT_NEAR(s[0].ang_acceleration, 90, 0);
    EXPECT_NEAR(s[0].ang_velocity, 180, 0);
    EXPECT_FALSE(s[0].vel_prev);
    EXPECT_EQ(s[0].next, 1);
    EXPECT_NEAR(s[1].ang_acceleration, 90, 1e-12);  // rad/s^2 stored in deg/s^2
    EXPECT_TRUE(s[1].vel_prev);                     // no velini: the previous speed
    EXPECT_NEAR(s[2].ang_velocity, 180, 1e-12);
    EXPECT_EQ(s[2].ref, Vec3(0.55, 0, 0.55));
    EXPECT_EQ(s[2].axis_p2, Vec3(0.5, 1, 0.5));
    EXPECT_EQ(s[3].kind, "mvcirace");
    EXPECT_NEAR(s[3].ang_acceleration, -30, 0);
    EXPECT_TRUE(s[3].vel_prev);
    EXPECT_NEAR(s[4].sinu_freq, 1.5, 0);
    EXPECT_NEAR(s[4].sinu_ampl, 30, 0);             // deg
    EXPECT_NEAR(s[4].sinu_phase, kPi / 2, 1e-15);   // rad
    EXPECT_FALSE(s[4].phase_prev);
    EXPECT_NEAR(s[5].sinu_ampl, 0.5 * 180 / kPi, 1e-12);
    EXPECT_TRUE(s[5].phase_prev);                   // no phase: the previous one goes on
    EXPECT_EQ(s[5].ref, Vec3(1, 0, 1));
}

TEST(GencaseMotion, SinusAndAceWithoutPhaseOrVeliniContinueThePreviousOne) {
    surge::test::TempDir d;
    const auto s = segments(d, R"(
    <mvrectsinu id="1" duration="1" anglesunits="degrees"><freq x="1" y="0" z="0" /><ampl x="0.1" y="0" z="0" /><phase x="90" y="0" z="0" /></mvrectsinu>
    <mvrectsinu id="2" duration="1"><freq x="1" y="0" z="0" /><ampl x="0.1" y="0" z="0" /></mvrectsinu>
    <mvrectace id="3" duration="1"><ace x="1" y="0" z="0" /></mvrectace>)");
    ASSERT_EQ(s.size(), 3u);
    EXPECT_NEAR(s[0].phase.x(), kPi / 2, 1e-15);  // stored in rad
    EXPECT_FALSE(s[0].phase_prev);
    EXPECT_TRUE(s[1].phase_prev);
    EXPECT_TRUE(s[2].vel_prev);
}

TEST(GencaseMotion, FileMotionsStoreTheirRowsInTheCase) {
    surge::test::TempDir d;
    // Columns as DualSPHysics' filemotionZ_T.dat: z first, then the time; comments, blank
    // lines, commas, semicolons and tabs as separators.
    surge::test::write_file(d / "data/z_t.csv", "# z; time\n0.0; 0.0\n\n0.1,0.5\n0.3\t1.5\n");
    surge::test::write_file(d / "rot.dat", "0 0\n1 1.5707963267948966\n3 0\n");
    surge::test::write_file(d / "txyz.dat", "0 1 2 3\n1 2 2 5\n");
    const auto s = segments(d, R"(
    <mvrectfile id="1" duration="2"><file name="data/z_t.csv" fields="2" fieldtime="1" fieldz="0" /></mvrectfile>
    <mvrotfile id="2" duration="3" anglesunits="radians">
      <file name="rot.dat" /><axisp1 x="0.5" y="0" z="0.5" /><axisp2 x="0.5" y="1" z="0.5" />
    </mvrotfile>
    <mvfile id="3" duration="1"><file name="txyz.dat" fields="4" fieldtime="0" fieldx="1" fieldz="3" /></mvfile>)");
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(s[0].kind, "mvrectfile");
    EXPECT_EQ(s[0].file, "data/z_t.csv");
    EXPECT_EQ(s[0].sample_time, (std::vector<double>{0, 0.5, 1.5}));
    ASSERT_EQ(s[0].sample_pos.size(), 3u);
    EXPECT_EQ(s[0].sample_pos[1], Vec3(0, 0, 0.1));  // no fieldx, fieldy: 0
    EXPECT_EQ(s[0].sample_pos[2], Vec3(0, 0, 0.3));
    EXPECT_EQ(s[1].kind, "mvrotfile");
    EXPECT_EQ(s[1].sample_time, (std::vector<double>{0, 1, 3}));
    ASSERT_EQ(s[1].sample_ang.size(), 3u);
    EXPECT_NEAR(s[1].sample_ang[1], 90, 1e-12);  // radians in the file, stored in deg
    EXPECT_EQ(s[1].axis_p1, Vec3(0.5, 0, 0.5));
    EXPECT_EQ(s[2].kind, "mvrectfile");  // mvfile: DualSPHysics' older name
    EXPECT_EQ(s[2].sample_pos[1], Vec3(2, 0, 5));
}

TEST(GencaseMotion, BadMotionFilesAreOneLineErrorsNamingFileAndLine) {
    surge::test::TempDir d;
    const std::string rect = R"(<mvrectfile id="1" duration="1"><file name="m.csv" fields="3" fieldtime="0" fieldx="1" fieldz="2" /></mvrectfile>)";
    // Missing file: named, on the XML's <file> line.
    std::string e = error_of(d, rect);
    EXPECT_NE(e.find("c_Def.xml:"), std::string::npos) << e;
    EXPECT_NE(e.find("<file>"), std::string::npos) << e;
    EXPECT_NE(e.find("m.csv' does not exist"), std::string::npos) << e;
    // A bad value: the data file's line and column.
    surge::test::write_file(d / "m.csv", "# t x z\n0 0 0\n0.5 abc 0.1\n");
    e = error_of(d, rect);
    EXPECT_NE(e.find("m.csv:3: <mvrectfile>: column 1 is 'abc', expected a finite number"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    // A short row, times that do not increase, a single row.
    surge::test::write_file(d / "m.csv", "0 0 0\n0.5 0.1\n");
    EXPECT_NE(error_of(d, rect).find("m.csv:2: <mvrectfile>: a row of 2 values, expected fields=3"), std::string::npos);
    surge::test::write_file(d / "m.csv", "0 0 0\n0.5 0 0\n0.5 1 1\n");
    EXPECT_NE(error_of(d, rect).find("m.csv:3: <mvrectfile>: time 0.5 is not after"), std::string::npos);
    surge::test::write_file(d / "m.csv", "0 0 0\n");
    EXPECT_NE(error_of(d, rect).find("expected at least two times"), std::string::npos);
    // A column outside fields is an error on the XML element.
    surge::test::write_file(d / "m.csv", "0 0 0\n1 1 1\n");
    e = error_of(d, R"(<mvrectfile id="1" duration="1"><file name="m.csv" fields="3" fieldtime="0" fieldx="3" /></mvrectfile>)");
    EXPECT_NE(e.find("<file>: fieldx=3 is not a column of fields=3"), std::string::npos) << e;
    // mvrotfile: the same reader (two values per row).
    surge::test::write_file(d / "r.dat", "0 0\n1 x\n");
    e = error_of(d, R"(<mvrotfile id="1" duration="1"><file name="r.dat" /><axisp1 x="0" y="0" z="0" /><axisp2 x="0" y="1" z="0" /></mvrotfile>)");
    EXPECT_NE(e.find("r.dat:2: <mvrotfile>: column 1 is 'x'"), std::string::npos) << e;
    // A missing required child is an error naming it.
    e = error_of(d, R"(<mvcir id="1" duration="1"><vel ang="10" /><axisp1 x="0" y="0" z="0" /><axisp2 x="0" y="1" z="0" /></mvcir>)");
    EXPECT_NE(e.find("<mvcir>"), std::string::npos) << e;
    EXPECT_NE(e.find("ref"), std::string::npos) << e;
}

// mvrotadvfile and mvpathfile: rows (angles in anglesunits, stored in degrees; positions in
// m), center, intrinsic, axes and movecenter read; the 2-D tank turns about y only, so an
// angle about x or z is refused there, as are a missing angle column and a bad sequence.
TEST(GencaseMotion, EulerFileMotionsStoreTheirRowsAndChecks) {
    surge::test::TempDir d;
    surge::test::write_file(d / "a.dat", "# t a1 a2 a3\n0 0 0 0\n1 0 0.5 0\n2 0 1.0 0\n");
    surge::test::write_file(d / "p.dat", "0 0.1 0 0.2 0 0 0\n1 0.3 0 0.4 0 20 0\n");
    const auto segs = segments(d, R"(
    <mvrotadvfile id="1" duration="2" anglesunits="radians" next="2"><file name="a.dat" fields="4" fieldtime="0" fieldang1="1" fieldang2="2" fieldang3="3" />
      <center x="0.55" y="0" z="0.55" /><intrinsic value="true" /><axes value="zyz" /></mvrotadvfile>
    <mvpathfile id="2" duration="1"><file name="p.dat" fields="7" fieldtime="0" fieldx="1" fieldz="3" fieldang1="4" fieldang2="5" fieldang3="6" />
      <center x="0.5" y="0" z="0.5" /><movecenter value="false" /></mvpathfile>)");
    ASSERT_EQ(segs.size(), 2u);
    const MotionSegment& a = segs[0];
    EXPECT_EQ(a.kind, "mvrotadvfile");
    EXPECT_EQ(a.sample_time, (std::vector<double>{0, 1, 2}));
    ASSERT_EQ(a.sample_euler.size(), 3u);
    EXPECT_NEAR(a.sample_euler[2].y(), 180 / kPi, 1e-12);   // 1 rad, stored in degrees
    EXPECT_EQ(a.euler_axes, "ZYZ");                          // read in any case
    EXPECT_TRUE(a.euler_intrinsic);
    EXPECT_EQ(a.center, Vec3(0.55, 0, 0.55));
    const MotionSegment& p = segs[1];
    EXPECT_EQ(p.kind, "mvpathfile");
    ASSERT_EQ(p.sample_pos.size(), 2u);
    EXPECT_EQ(p.sample_pos[1], Vec3(0.3, 0, 0.4));   // fieldx, fieldz; y not given
    EXPECT_EQ(p.sample_euler[1], Vec3(0, 20, 0));
    EXPECT_EQ(p.euler_axes, "XYZ");                    // the default
    EXPECT_FALSE(p.euler_intrinsic);
    EXPECT_FALSE(p.movecenter);

    std::string e = error_of(d, R"(<mvrotadvfile id="1" duration="1"><file name="a.dat" fields="4" fieldtime="0" fieldang1="1" fieldang3="3" /></mvrotadvfile>)");
    EXPECT_NE(e.find("<file>: needs fieldang2"), std::string::npos) << e;
    e = error_of(d, R"(<mvrotadvfile id="1" duration="1"><file name="a.dat" fields="4" fieldtime="0" fieldang1="1" fieldang2="2" fieldang3="3" /><axes value="XXY" /></mvrotadvfile>)");
    EXPECT_NE(e.find("<axes>: axes must be three of X, Y, Z"), std::string::npos) << e;
    // The same file read as angles about x: the 2-D tank refuses it, on the segment's line.
    e = error_of(d, R"(<mvrotadvfile id="1" duration="1"><file name="a.dat" fields="4" fieldtime="0" fieldang1="2" fieldang2="1" fieldang3="3" /></mvrotadvfile>)");
    EXPECT_NE(e.find("<mvrotadvfile>: a 2-D case turns about y only"), std::string::npos) << e;
}

TEST(GencaseMotion, CheckListsTheFileMotionsAsUsed) {
    surge::test::TempDir d;
    surge::test::write_file(d / "m.csv", "0 0 0\n1 0.1 0.2\n");
    surge::test::write_file(d / "p.dat", "0 0 0 0 0 0 0\n1 0.1 0 0.2 0 10 0\n");
    surge::test::write_file(d / "c_Def.xml", with_motion(R"(
    <mvcirsinu id="1" duration="1" next="2"><freq v="1" /><ampl v="10" /><ref x="1" y="0" z="1" /><axisp1 x="0" y="0" z="0" /><axisp2 x="0" y="1" z="0" /></mvcirsinu>
    <mvrectfile id="2" duration="1" next="3"><file name="m.csv" fields="3" fieldtime="0" fieldx="1" fieldz="2" /></mvrectfile>
    <mvpathfile id="3" duration="1"><file name="p.dat" fields="7" fieldtime="0" fieldx="1" fieldy="2" fieldz="3" fieldang1="4" fieldang2="5" fieldang3="6" /><movecenter value="true" /></mvpathfile>)"));
    const auto r = surge::test::run_surge("gencase --check '" + (d / "c_Def.xml").string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;  // nothing is refused
    for (const char* used : {"casedef/motion/objreal/mvcirsinu/ampl@v=\"10\"", "casedef/motion/objreal/mvcirsinu/ref",
                             "casedef/motion/objreal/mvrectfile/file@fieldz=\"2\"",
                             "casedef/motion/objreal/mvpathfile/file@fieldang2=\"5\""})
        EXPECT_NE(r.output.find(std::string("used              ") + used), std::string::npos) << used << "\n" << r.output;
    EXPECT_NE(r.output.find("used differently  casedef/motion/objreal/mvpathfile  -- the change since the file's first row"),
              std::string::npos) << r.output;
    EXPECT_NE(r.output.find("used differently  casedef/motion/objreal/mvpathfile/movecenter  -- true (Surge's default)"),
              std::string::npos) << r.output;
}

// begin@finish, the time the motion ends (DualSPHysics): the chain is written out as it runs
// up to finish, loops included, the running segment cut there, and an mvnull then holds the
// object where it is. Here: start 0.1 s, a 0.1 s mvrect at 1 m/s looping on itself, finish
// 0.35 s: a wait of 0.1 s, two whole passes and half of one, 0.25 m in all, then still.
TEST(GencaseMotion, BeginFinishEndsTheMotionWhereItIs) {
    surge::test::TempDir d;
    const auto s = segments(d, R"(<begin mov="1" start="0.1" finish="0.35" />
    <mvrect id="1" duration="0.1" next="1"><vel x="1" y="0" z="0" /></mvrect>)");
    ASSERT_EQ(s.size(), 5u);
    const std::vector<std::string> kinds = {"wait", "mvrect", "mvrect", "mvrect", "mvnull"};
    const std::vector<double> durations = {0.1, 0.1, 0.1, 0.05, 0};
    double moved = 0, t = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        EXPECT_EQ(s[i].kind, kinds[i]) << i;
        EXPECT_NEAR(s[i].duration, durations[i], 1e-12) << i;
        EXPECT_EQ(s[i].next, i + 1 < s.size() ? int(i + 1) : -1) << i;
        if (s[i].kind == "mvrect") moved += s[i].velocity.x() * s[i].duration;
        t += s[i].duration;
    }
    EXPECT_NEAR(moved, 0.25, 1e-12);
    EXPECT_NEAR(t, 0.35, 1e-12);
    // A chain that ends before finish is left as it is.
    surge::test::TempDir d2;
    const auto early = segments(d2, R"(<begin mov="1" start="0" finish="5" />
    <mvrect id="1" duration="0.1"><vel x="1" y="0" z="0" /></mvrect>)");
    ASSERT_EQ(early.size(), 1u);
    EXPECT_EQ(early[0].next, -1);
    // finish must come after start; the error names its line and element.
    surge::test::TempDir d3;
    const std::string e = error_of(d3, R"(<begin mov="1" start="0.5" finish="0.5" />
    <mvrect id="1" duration="0.1"><vel x="1" y="0" z="0" /></mvrect>)");
    EXPECT_NE(e.find("<begin>"), std::string::npos) << e;
    EXPECT_NE(e.find("finish must be later than start"), std::string::npos) << e;
    // A negative finish is DualSPHysics' "none" (its default, -1).
    surge::test::TempDir d4;
    const auto none = segments(d4, R"(<begin mov="1" start="0" finish="-1" />
    <mvrect id="1" duration="0.1" next="1"><vel x="1" y="0" z="0" /></mvrect>)");
    ASSERT_EQ(none.size(), 1u);
    EXPECT_EQ(none[0].next, 0);
    // Several begins (DualSPHysics allows them) are refused, not half read.
    surge::test::TempDir d5;
    const std::string two = error_of(d5, R"(<begin mov="1" start="0" finish="0.5" /><begin mov="1" start="1" />
    <mvrect id="1" duration="0.1"><vel x="1" y="0" z="0" /></mvrect>)");
    EXPECT_NE(two.find("a second <begin> in one objreal is not supported"), std::string::npos) << two;
}
