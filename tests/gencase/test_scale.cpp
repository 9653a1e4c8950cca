// `surge scale CASE.xml S -o OUT.xml` (issue 7): Froude similarity of a case XML.
//  1. gencase of a case scaled by S gives the same particles, each at S times its
//     original position: the lattice is pointref + i dp, and pointref, dp and every shape
//     coordinate are multiplied by S, so the same lattice points fall inside the same
//     shapes (gencase's inside tolerances are in units of dp, so they scale too).
//  2. Every number in the XML obeys the rules of docs/gencase.md ("surge scale"): the
//     rules are written out again here (expected_factor), on purpose independently of the
//     implementation's table, and both files are compared attribute by attribute.
//  3. Bad input: one error line naming what is wrong, exit code != 0, no output file.
#include "surge/core/case_file.hpp"
#include "surge/gencase/gencase.hpp"
#include "surge/gencase/shape.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>

namespace {
namespace fs = std::filesystem;
using surge::test::TempDir;
using tinyxml2::XMLElement;

constexpr double kS = 20;

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

surge::test::CommandResult scale(const fs::path& in, const std::string& s, const fs::path& out) {
    return surge::test::run_surge("scale " + q(in) + " " + s + " -o " + q(out));
}

// A small 2-D case that uses what the flume examples lack: a floating body with given
// mass, inertia and initial velocities, a moving box (mvrect, mvrot, mvrectsinu), fixed
// hswl and speedsystem, laminar viscosity, velocity gauges, a box and a cylinder absorber
// (dampingbox, dampingcylinder) and a simulation domain.
const char* kHandXml = R"XML(<?xml version="1.0" encoding="UTF-8" ?>
<!-- hand-written 2-D case for surge scale -->
<case>
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" />
            <rhop0 value="1000" />
            <hswl value="0.3" auto="false" />
            <gamma value="7" />
            <speedsystem value="1.7" auto="false" />
            <coefsound value="20" />
            <speedsound value="0" auto="true" />
            <coefh value="1.2" />
            <cflnumber value="0.2" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.02" units_comment="metres (m)">
                <pointmin x="-0.1" y="0" z="-0.1" />
                <pointmax x="1.1" y="0" z="1.1" />
            </definition>
            <commands>
                <mainlist>
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>bottom | left | right</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="1" y="2" z="1" />
                    </drawbox>
                    <!-- a moving paddle -->
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.1" y="-1" z="0.1" />
                        <size x="0.06" y="2" z="0.5" />
                    </drawbox>
                    <!-- a floating box above the water -->
                    <setmkbound mk="2" />
                    <move x="0.5" y="0" z="0.5" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0" y="-1" z="0" />
                        <size x="0.1" y="2" z="0.1" />
                    </drawbox>
                    <matrixreset />
                    <setmkfluid mk="0" />
                    <fillbox x="0.7" y="0" z="0.1">
                        <modefill>void</modefill>
                        <point x="0" y="-1" z="0" />
                        <size x="1" y="2" z="0.3" />
                    </fillbox>
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="2">
                <massbody value="5" />
                <center x="0.55" y="0" z="0.55" />
                <inertia x="0.01" y="0.02" z="0.03" />
                <linearvelini x="0.1" y="0" z="-0.2" />
                <angularvelini x="0" y="0.5" z="0" />
            </floating>
        </floatings>
        <motion>
            <objreal ref="1">
                <begin mov="1" start="0.1" />
                <mvrect id="1" duration="0.5" next="2">
                    <vel x="0.2" y="0" z="0.05" />
                </mvrect>
                <mvrot id="2" duration="0.3" next="3" anglesunits="degrees">
                    <vel ang="10" />
                    <axisp1 x="0.13" y="-1" z="0.1" />
                    <axisp2 x="0.13" y="1" z="0.1" />
                </mvrot>
                <mvrectsinu id="3" duration="1" anglesunits="degrees">
                    <freq x="1.5" y="0" z="0" />
                    <ampl x="0.05" y="0" z="0" />
                    <phase x="90" y="0" z="0" />
                </mvrectsinu>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <special>
            <gauges>
                <default>
                    <computedt value="0.01" />
                    <computetime start="0.1" end="2" />
                </default>
                <swl name="g1">
                    <pointdp value="0.01" />
                    <point0 x="0.6" y="0" z="0" />
                    <point2 x="0.6" y="0" z="0.5" />
                </swl>
                <velocity name="v1">
                    <point x="0.6" y="0" z="0.1" />
                </velocity>
            </gauges>
            <damping>
                <dampingbox>
                    <directions value="right" />
                    <limitmin><pointini x="0.7" y="-1" z="-0.1" /><pointend x="0.9" y="1" z="1" /></limitmin>
                    <limitmax><pointini x="0.7" y="-1" z="-0.1" /><pointend x="1" y="1" z="1" /></limitmax>
                    <overlimit value="0.05" />
                    <redumax value="20" />
                </dampingbox>
                <dampingcylinder>
                    <point1 x="0.5" y="0" z="0.2" />
                    <point2 x="0.5" y="1" z="0.2" />
                    <limitmin radius="0.1" />
                    <limitmax radius="0.15" />
                    <overlimit value="0.02" />
                    <redumax value="5" />
                </dampingcylinder>
            </damping>
        </special>
        <parameters>
            <parameter key="ViscoTreatment" value="3" comment="laminar" />
            <parameter key="Visco" value="1e-6" />
            <parameter key="DtFixed" value="1e-5" />
            <parameter key="TimeMax" value="1" />
            <parameter key="TimeOut" value="0.05" />
            <simulationdomain>
                <posmin x="default-10%" y="default" z="default+0.1" />
                <posmax x="default" y="default" z="1.5" />
            </simulationdomain>
        </parameters>
    </execution>
</case>
)XML";

// ---- 2. the rules, attribute by attribute -------------------------------------------------

enum class Kind { Same, Length, Time, Velocity, AngVel, Freq, Mass, Inertia, DomainLength, Pressure,
                  Force, Torque, LinStiffness, LinDamping, TorStiffness, TorDamping };

bool is_xyz(const std::string& a) { return a == "x" || a == "y" || a == "z"; }
bool auto_off(const XMLElement* e) { return e->Attribute("auto", "false"); }
std::string parent_of(const XMLElement* e) {
    const XMLElement* p = e->Parent() ? e->Parent()->ToElement() : nullptr;
    return p ? p->Name() : "";
}

// docs/gencase.md, "surge scale", as a function of (element, attribute).
Kind expected_kind(const XMLElement* e, const std::string& a) {
    const std::string el = e->Name(), up = parent_of(e);
    const bool v = a == "value";
    // lengths
    if (el == "definition" && a == "dp") return Kind::Length;
    if ((el == "pointref" || el == "pointmin" || el == "pointmax") && is_xyz(a)) return Kind::Length;
    if ((up == "drawbox" || up == "drawprism" || up == "drawbeach" || up == "fillbox") &&
        (el == "point" || el == "size" || el == "endpoint") && is_xyz(a))
        return Kind::Length;
    if ((el == "fillbox" || el == "move" || el == "drawmove" || el == "drawscale") && is_xyz(a)) return Kind::Length;
    if (el == "hswl" && v && auto_off(e)) return Kind::Length;
    if ((el == "point0" || el == "point2" || (el == "point" && up == "velocity")) && is_xyz(a)) return Kind::Length;
    if (el == "pointdp" && v) return Kind::Length;
    if (up == "piston_solitary" && v && (el == "depth" || el.rfind("waveheight", 0) == 0)) return Kind::Length;
    if ((el == "center" || el == "axisp1" || el == "axisp2" || el == "ampl") && is_xyz(a)) return Kind::Length;
    if ((el == "posmin" || el == "posmax") && up == "onlypos" && is_xyz(a)) return Kind::Length;
    if (el == "posmin" || el == "posmax") return Kind::DomainLength;
    // casedef/initials: velocities, the profiles' heights, displacements
    if (el == "velocity" && up == "initials" && is_xyz(a)) return Kind::Velocity;
    // execution/special/shifting: the zones' corners and edges, the rotation axis' points
    if (up == "shiftingzone" && is_xyz(a) &&
        (el == "posref" || el == "size" || el == "vecx" || el == "vecy" || el == "vecz"))
        return Kind::Length;
    if (up == "rotateaxis" && (el == "point1" || el == "point2") && is_xyz(a)) return Kind::Length;
    // execution/special/initialize: fluidvelocity as initials' velocity; the normals' points
    if ((up == "boundnormal_plane" && el == "point") || el == "center1" || el == "center2")
        if (is_xyz(a)) return Kind::Length;
    if (up == "boundnormal_sphere" || up == "boundnormal_cylinder")
        if (el == "radius" && (v || a == "v")) return Kind::Length;
    if ((el == "velocity" && (up == "velocity" || up == "fluidvelocity")) || el == "velocity2" || el == "velocity3") {
        if (a[0] == 'v') return Kind::Velocity;
        if (a[0] == 'z') return Kind::Length;
    }
    if (el == "moverandom" && a.rfind("dp", 0) == 0) return Kind::Length;
    if ((el == "pos1" || el == "pos2") && up == "densitygradient" && is_xyz(a)) return Kind::Length;
    if (el == "posswl" && is_xyz(a)) return Kind::Length;
    if (el == "b" && up == "densitydepth" && v) return Kind::Pressure;   // rhop0 g depth / b stays the same
    if ((el == "pointini" || el == "pointend" || ((el == "point1" || el == "point2") && up == "dampingcylinder")) &&
        is_xyz(a))
        return Kind::Length;
    if ((el == "limitmin" || el == "limitmax") && (a == "radius" || is_xyz(a))) return Kind::Length;
    if (el == "savemotion" && (a == "xpos" || a == "ypos" || a == "zpos")) return Kind::Length;
    if (el == "savemotion" && (a == "time" || a == "timedt")) return Kind::Time;
    const bool series = el == "saveserie" || el == "saveseriewaves" || el == "calcserielength";
    if (series && (a == "timemin" || a == "timemax" || a == "timedt")) return Kind::Time;
    if (series && a == "xpos") return Kind::Length;
    const bool paddle = up == "piston" || up == "piston_spectrum" || up == "flap" || up == "flap_spectrum";
    if (paddle && v && (el == "depth" || el == "waveheight" || el == "variabledraft")) return Kind::Length;
    if ((el == "flapaxis0" || el == "flapaxis1") && is_xyz(a)) return Kind::Length;
    if (paddle && v &&
        (el == "start" || el == "duration" || el == "waveperiod" || el == "ramptime" || el == "serieini"))
        return Kind::Time;
    if (el == "overlimit" && v) return Kind::Length;
    // chrono links: N m/rad, N m s/rad (joints); N/m, N s/m (springs); N (Coulomb damper)
    if ((el == "rotpoint" || el == "point_fb1" || el == "point_fb2") && is_xyz(a)) return Kind::Length;
    if (v && (el == "rest_length" || (up == "savevtk" && (el == "radius" || el == "length")))) return Kind::Length;
    if (v && up == "link_pulley" && (el == "radius" || el == "radius2")) return Kind::Length;
    if (v && (up == "link_hinge" || up == "link_spheric")) {
        if (el == "stiffness") return Kind::TorStiffness;
        if (el == "damping") return Kind::TorDamping;
    }
    if (v && up == "link_linearspring") {
        if (el == "stiffness") return Kind::LinStiffness;
        if (el == "damping") return Kind::LinDamping;
    }
    if (v && up == "link_coulombdamping" && el == "damping") return Kind::Force;
    if (el == "redumax" && v) return Kind::Freq;   // a rate: dt redumax stays the same
    // times
    if (el == "parameter" && v) {
        for (const char* k : {"TimeMax", "TimeOut", "DtIni", "DtMin", "DtFixed", "FtPause"})
            if (e->Attribute("key", k)) return Kind::Time;
        return Kind::Same;
    }
    if (el == "computedt" && v) return Kind::Time;
    if (el == "savedata" && up == "chrono" && v) return Kind::Time;
    if (el == "computetime" && (a == "start" || a == "end")) return Kind::Time;
    if (el == "begin" && a == "start") return Kind::Time;
    if (a == "duration") return Kind::Time;
    if (el == "start" && up == "piston_solitary" && v) return Kind::Time;
    // velocities, angular velocities, frequencies
    if ((el == "speedsystem" || el == "speedsound") && v && auto_off(e)) return Kind::Velocity;
    // a floating's time lists: times, then the vector in its own unit ("none" stays none)
    if ((el == "vel" || el == "force") && a == "time" &&
        (up == "linearvel" || up == "angularvel" || up == "linearforce" || up == "angularforce"))
        return Kind::Time;
    if (el == "vel" && up == "linearvel" && is_xyz(a)) return Kind::Velocity;
    if (el == "vel" && up == "angularvel" && is_xyz(a)) return Kind::AngVel;
    if (el == "force" && up == "linearforce" && is_xyz(a)) return Kind::Force;
    if (el == "force" && up == "angularforce" && is_xyz(a)) return Kind::Torque;
    if ((el == "linearvelini" || (el == "vel" && up == "mvrect")) && is_xyz(a)) return Kind::Velocity;
    if ((el == "angularvelini" && is_xyz(a)) || (el == "vel" && up == "mvrot" && a == "ang")) return Kind::AngVel;
    if (el == "freq" && is_xyz(a)) return Kind::Freq;
    // masses and inertias
    if (el == "massbody" && v) return Kind::Mass;
    if (el == "inertia" && is_xyz(a)) return Kind::Inertia;
    return Kind::Same;
}

double factor(Kind k, int dim) {
    switch (k) {
        case Kind::Length:
        case Kind::Pressure:
        case Kind::DomainLength: return kS;
        case Kind::Time:
        case Kind::Velocity: return std::sqrt(kS);
        case Kind::AngVel:
        case Kind::Freq: return 1 / std::sqrt(kS);
        case Kind::Mass: return std::pow(kS, dim);
        case Kind::Inertia: return std::pow(kS, dim + 2);
        case Kind::Force: return std::pow(kS, dim);
        case Kind::Torque: return std::pow(kS, dim + 1);
        case Kind::LinStiffness: return std::pow(kS, dim - 1);
        case Kind::LinDamping: return std::pow(kS, dim - 0.5);
        case Kind::TorStiffness: return std::pow(kS, dim + 1);
        case Kind::TorDamping: return std::pow(kS, dim + 1.5);
        default: return 1;
    }
}

struct Tally {
    std::map<Kind, int> n;
    std::vector<std::string> problems;
    int count(Kind k) const { return n.count(k) ? n.at(k) : 0; }
};

double num(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

void compare_value(const XMLElement* e, const std::string& a, const std::string& orig, const std::string& got,
                   int dim, Tally& t) {
    const Kind k = expected_kind(e, a);
    ++t.n[k];
    auto where = [&] { return std::string("line ") + std::to_string(e->GetLineNum()) + " <" + e->Name() + "> " + a; };
    if (k == Kind::Same) {
        if (orig != got) t.problems.push_back(where() + ": \"" + orig + "\" became \"" + got + "\", expected unchanged");
        return;
    }
    std::string o = orig, g = got;
    if (k == Kind::DomainLength && o.rfind("default", 0) == 0) {
        // default: unchanged; default-N%: a fraction, unchanged; default+N: N x S.
        if (o == "default" || o.back() == '%') {
            if (o != g) t.problems.push_back(where() + ": \"" + o + "\" became \"" + g + "\"");
            return;
        }
        if (g.rfind("default", 0) != 0) {
            t.problems.push_back(where() + ": lost its default");
            return;
        }
        o = o.substr(7), g = g.substr(7);
    }
    const double expect = num(o) * factor(k, dim), have = num(g);
    // The writer prints the shortest text that reads back as the same double; 1e-12
    // relative allows only for a different rounding of the factor.
    if (std::fabs(have - expect) > 1e-12 * std::fabs(expect))
        t.problems.push_back(where() + ": " + o + " became " + g + ", expected " + std::to_string(expect));
}

void compare_elements(const XMLElement* a, const XMLElement* b, int dim, Tally& t) {
    if (std::strcmp(a->Name(), b->Name())) {
        t.problems.push_back("line " + std::to_string(a->GetLineNum()) + ": <" + a->Name() + "> became <" + b->Name() + ">");
        return;
    }
    std::set<std::string> seen;
    for (const auto* at = a->FirstAttribute(); at; at = at->Next()) {
        seen.insert(at->Name());
        const char* got = b->Attribute(at->Name());
        if (!got) t.problems.push_back(std::string("<") + a->Name() + "> lost attribute " + at->Name());
        else compare_value(a, at->Name(), at->Value(), got, dim, t);
    }
    for (const auto* at = b->FirstAttribute(); at; at = at->Next())
        if (!seen.count(at->Name())) t.problems.push_back(std::string("<") + b->Name() + "> gained attribute " + at->Name());
    if (std::string(a->GetText() ? a->GetText() : "") != (b->GetText() ? b->GetText() : ""))
        t.problems.push_back(std::string("<") + a->Name() + "> text changed");
    const XMLElement* kb = b->FirstChildElement();
    for (const XMLElement* ka = a->FirstChildElement(); ka; ka = ka->NextSiblingElement()) {
        if (!kb) {
            t.problems.push_back(std::string("<") + a->Name() + "> lost child <" + ka->Name() + ">");
            return;
        }
        compare_elements(ka, kb, dim, t);
        kb = kb->NextSiblingElement();
    }
    for (; kb; kb = kb->NextSiblingElement())  // only drawfilestl may gain its drawscale
        if (std::strcmp(kb->Name(), "drawscale") || std::strcmp(a->Name(), "drawfilestl"))
            t.problems.push_back(std::string("<") + a->Name() + "> gained child <" + kb->Name() + ">");
}

void collect_comments(const tinyxml2::XMLNode* n, std::vector<std::string>& out) {
    for (const tinyxml2::XMLNode* k = n->FirstChild(); k; k = k->NextSibling()) {
        if (k->ToComment()) out.push_back(k->Value());
        collect_comments(k, out);
    }
}

struct Compared {
    Tally tally;
    std::string header;  // the comment surge scale adds
};

Compared compare_files(const fs::path& orig, const fs::path& scaled, int dim) {
    tinyxml2::XMLDocument a, b;
    EXPECT_EQ(a.LoadFile(orig.string().c_str()), tinyxml2::XML_SUCCESS) << orig;
    EXPECT_EQ(b.LoadFile(scaled.string().c_str()), tinyxml2::XML_SUCCESS) << scaled;
    Compared c;
    if (!a.RootElement() || !b.RootElement()) return c;
    compare_elements(a.RootElement(), b.RootElement(), dim, c.tally);
    // Every comment kept, in order, after the one surge scale puts at the top.
    std::vector<std::string> ca, cb;
    collect_comments(&a, ca);
    collect_comments(&b, cb);
    EXPECT_EQ(cb.size(), ca.size() + 1);
    if (!cb.empty()) {
        c.header = cb[0];
        EXPECT_EQ(std::vector<std::string>(cb.begin() + 1, cb.end()), ca);
        // The note is the first thing after the declaration.
        const tinyxml2::XMLNode* n = b.FirstChild();
        if (n && n->ToDeclaration()) n = n->NextSibling();
        EXPECT_TRUE(n && n->ToComment() && c.header == n->Value()) << "the note is not at the top";
    }
    return c;
}

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v) s += x + "\n";
    return s;
}

// ---- 1. gencase of the scaled case --------------------------------------------------------

nlohmann::json summary(const fs::path& dir) {
    std::ifstream f(dir / "case_summary.json");
    return nlohmann::json::parse(f);
}

// gencase of both files; same counts per type; scaled position = S x original position.
void expect_same_particles_scaled(const fs::path& orig_xml, const fs::path& scaled_xml, const TempDir& d) {
    const fs::path a = d / "orig_case", b = d / "scaled_case";
    const auto ra = surge::test::run_surge("gencase " + q(orig_xml) + " " + q(a) + " --quiet");
    ASSERT_EQ(ra.exit_code, 0) << ra.output;
    const auto rb = surge::test::run_surge("gencase " + q(scaled_xml) + " " + q(b) + " --quiet");
    ASSERT_EQ(rb.exit_code, 0) << rb.output;
    const auto ja = summary(a), jb = summary(b);
    for (const char* t : {"fixed", "moving", "floating", "fluid", "total"})
        EXPECT_EQ(ja["counts"][t], jb["counts"][t]) << orig_xml << ": " << t;
    EXPECT_GT(ja["counts"]["fluid"].get<long>(), 0);
    const auto ma = surge::read_case_file((a / "case.h5").string());
    const auto mb = surge::read_case_file((b / "case.h5").string());
    ASSERT_EQ(ma.particles.size(), mb.particles.size());
    EXPECT_EQ(ma.dim, mb.dim);
    EXPECT_NEAR(mb.dp / ma.dp, kS, 1e-12 * kS);
    // A position is pointref + i dp, a few roundings of a double: 1e-9 relative (with dp
    // as the scale of coordinates near zero) is far above that and far below a lattice
    // shift, which would be a whole S dp.
    std::size_t bad = 0;
    for (std::size_t i = 0; i < ma.particles.size(); ++i) {
        EXPECT_EQ(ma.particles.type[i], mb.particles.type[i]);
        EXPECT_EQ(ma.particles.mk[i], mb.particles.mk[i]);
        for (int c = 0; c < 3; ++c) {
            const double want = kS * ma.particles.pos[3 * i + c], got = mb.particles.pos[3 * i + c];
            if (std::fabs(got - want) > 1e-9 * (std::fabs(want) + mb.dp)) ++bad;
        }
    }
    EXPECT_EQ(bad, 0u) << orig_xml << ": coordinates not at S x the original";
    // Floating masses x S^D (given massbody, or rhopbody x count x dp^D).
    ASSERT_EQ(ma.floatings.size(), mb.floatings.size());
    for (std::size_t f = 0; f < ma.floatings.size(); ++f)
        EXPECT_NEAR(mb.floatings[f].mass / ma.floatings[f].mass, std::pow(kS, ma.dim), 1e-9 * std::pow(kS, ma.dim));
}

fs::path scaled_example(const std::string& name, const TempDir& d) {
    const fs::path out = d / ("scaled_" + name);
    const auto r = scale(surge::test::example(name), "20", out);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return out;
}
}  // namespace

TEST(Scale, FlumeScaledBy20GivesTheSameParticlesAt20TimesThePositions) {
    TempDir d;
    expect_same_particles_scaled(surge::test::example("flume2d_coarse.xml"), scaled_example("flume2d_coarse.xml", d), d);
}

TEST(Scale, FlatFlumeScaledBy20GivesTheSameParticlesAt20TimesThePositions) {
    TempDir d;
    expect_same_particles_scaled(surge::test::example("flat_flume2d_coarse.xml"),
                                 scaled_example("flat_flume2d_coarse.xml", d), d);
}

TEST(Scale, HandWrittenCaseScaledGivesTheSameParticles) {
    TempDir d;
    surge::test::write_file(d / "hand.xml", kHandXml);
    const auto r = scale(d / "hand.xml", "20", d / "out" / "hand_x20.xml");
    // The output folder must exist: nothing is created behind the user's back.
    EXPECT_NE(r.exit_code, 0);
    fs::create_directories(d / "out");
    const auto r2 = scale(d / "hand.xml", "20", d / "out" / "hand_x20.xml");
    ASSERT_EQ(r2.exit_code, 0) << r2.output;
    expect_same_particles_scaled(d / "hand.xml", d / "out" / "hand_x20.xml", d);
}

// An STL body scaled into another folder: drawscale x S is added, the file name rewritten.
TEST(Scale, StlGetsDrawscaleAndItsPathFollowsTheOutput) {
    TempDir d;
    fs::create_directories(d / "in");
    fs::create_directories(d / "out");
    surge::gencase::write_stl_box((d / "in" / "cube.stl").string(), surge::Vec3(0.1, 0.1, 0.1),
                                  surge::Vec3(0.04, 0.04, 0.04));
    surge::test::write_file(d / "in" / "stl.xml", R"(<?xml version="1.0" ?>
<case><casedef>
  <constantsdef><coefh value="1.0" /></constantsdef>
  <geometry>
    <definition dp="0.01"><pointmin x="0" y="0" z="0" /><pointmax x="0.3" y="0.3" z="0.3" /></definition>
    <commands><mainlist>
      <setmkfluid mk="0" />
      <drawbox><boxfill>solid</boxfill><point x="0.2" y="0.2" z="0" /><size x="0.05" y="0.05" z="0.05" /></drawbox>
      <setmkbound mk="3" />
      <drawfilestl file="cube.stl"><drawmove x="0.01" y="0" z="0.02" /></drawfilestl>
    </mainlist></commands>
  </geometry>
  <floatings><floating mkbound="3" rhopbody="2000" /></floatings>
</casedef></case>
)");
    const fs::path out = d / "out" / "stl_x20.xml";
    const auto r = scale(d / "in" / "stl.xml", "20", out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile(out.string().c_str()), tinyxml2::XML_SUCCESS);
    const XMLElement* stl = doc.RootElement()->FirstChildElement("casedef")->FirstChildElement("geometry")
                                ->FirstChildElement("commands")->FirstChildElement("mainlist")
                                ->FirstChildElement("drawfilestl");
    ASSERT_TRUE(stl);
    EXPECT_STREQ(stl->Attribute("file"), "../in/cube.stl");
    const XMLElement* ds = stl->FirstChildElement("drawscale");
    ASSERT_TRUE(ds);
    for (const char* c : {"x", "y", "z"}) EXPECT_DOUBLE_EQ(ds->DoubleAttribute(c), kS);
    const Compared cmp = compare_files(d / "in" / "stl.xml", out, 3);
    // file is the one attribute allowed to change without a factor.
    for (const auto& p : cmp.tally.problems) EXPECT_NE(p.find("<drawfilestl> file"), std::string::npos) << p;
    expect_same_particles_scaled(d / "in" / "stl.xml", out, d);
}

TEST(Scale, EveryNumberOfTheFlumesObeysTheRules) {
    TempDir d;
    for (const auto& [name, dim] : std::vector<std::pair<std::string, int>>{
             {"flume2d_coarse.xml", 2}, {"flat_flume2d_coarse.xml", 2}, {"flume3d_coarse.xml", 3}}) {
        const Compared c = compare_files(surge::test::example(name), scaled_example(name, d), dim);
        EXPECT_TRUE(c.tally.problems.empty()) << name << ":\n" << join(c.tally.problems);
        // The table must have met the case's numbers (a comparison of nothing proves nothing).
        EXPECT_GE(c.tally.count(Kind::Length), 30) << name;
        EXPECT_GE(c.tally.count(Kind::Time), 3) << name;
        EXPECT_NE(c.header.find("S = 20 (" + std::to_string(dim) + "-D case)"), std::string::npos) << c.header;
        EXPECT_NE(c.header.find("surface tension"), std::string::npos) << c.header;
        EXPECT_NE(c.header.find("artificial viscosity"), std::string::npos) << c.header;
    }
    // The boulder's given mass: x S^2 per unit width in 2-D, x S^3 in 3-D.
    tinyxml2::XMLDocument a2, a3;
    ASSERT_EQ(a2.LoadFile((d / "scaled_flume2d_coarse.xml").string().c_str()), tinyxml2::XML_SUCCESS);
    ASSERT_EQ(a3.LoadFile((d / "scaled_flume3d_coarse.xml").string().c_str()), tinyxml2::XML_SUCCESS);
    auto massbody = [](const tinyxml2::XMLDocument& doc) {
        return doc.RootElement()->FirstChildElement("casedef")->FirstChildElement("floatings")
            ->FirstChildElement("floating")->FirstChildElement("massbody")->DoubleAttribute("value");
    };
    EXPECT_NEAR(massbody(a2), 0.2015 * 400, 1e-12 * 80.6);
    EXPECT_NEAR(massbody(a3), 0.002015 * 8000, 1e-12 * 16.12);
}

// casedef/initials (velocity vectors and profiles, moverandom, move, densityuniform,
// densitygradient, densitydepth, with onlypos): every number obeys the rules, and the scaled
// case's particles are the original's at S times the positions (moverandom's displacements
// and move's vector scale with them), with the same densities (Froude similarity keeps
// rho; the hydrostatic law's rhop0 g depth / b is the same at both scales).
TEST(Scale, InitialsScaleAsTheirDimensions) {
    TempDir d;
    std::string xml = surge::test::read_file(surge::test::source_dir() / "tests/gencase/cases/CaseInitials_Def.xml");
    const std::string at = "<moverandom mkfluid=\"1\"";
    ASSERT_NE(xml.find(at), std::string::npos);
    xml.insert(xml.find(at), "<move mkfluid=\"0\" x=\"0.004\" y=\"0\" z=\"0\"><onlypos><posmax x=\"0.5\" /></onlypos></move>"
                             "<densityuniform mkfluid=\"1\" rhop=\"1003\" />\n            "
                             "<densitygradient mkfluid=\"0\"><pos1 x=\"0\" y=\"0\" z=\"0\" rhop=\"1000\" />"
                             "<pos2 x=\"0\" y=\"0\" z=\"0.4\" rhop=\"1004\" /><onlypos><posmin x=\"0.6\" /></onlypos></densitygradient>"
                             "<densitydepth mkfluid=\"1\"><posswl x=\"0\" y=\"0\" z=\"0.5\" /><gravity x=\"0\" y=\"0\" z=\"-9.81\" />"
                             "<b value=\"2e5\" /></densitydepth>\n            ");
    // execution/special/initialize: a fluidvelocity (its profile's v and z) and the normals.
    const std::string params = "<parameters>";
    ASSERT_NE(xml.find(params), std::string::npos);
    xml.insert(xml.find(params), "<special><initialize><fluidvelocity mkfluid=\"0\"><direction x=\"1\" y=\"0\" z=\"0\" />"
                                 "<velocity2 v=\"0.1\" v2=\"0.3\" z=\"0\" z2=\"0.4\" /><onlypos><posmax x=\"0.5\" /></onlypos>"
                                 "</fluidvelocity><boundnormal_plane mkbound=\"0\"><point x=\"0\" y=\"0\" z=\"0.01\" />"
                                 "<normal x=\"0\" y=\"0\" z=\"1\" /><maxdisth v=\"2\" /></boundnormal_plane>"
                                 "<boundnormal_sphere mkbound=\"0\"><center x=\"0.5\" y=\"0\" z=\"0.5\" /><radius v=\"0.2\" />"
                                 "</boundnormal_sphere></initialize></special>\n        ");
    surge::test::write_file(d / "ini.xml", xml);
    const auto r = scale(d / "ini.xml", "20", d / "ini_x20.xml");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Compared c = compare_files(d / "ini.xml", d / "ini_x20.xml", 2);
    EXPECT_TRUE(c.tally.problems.empty()) << join(c.tally.problems);
    EXPECT_GE(c.tally.count(Kind::Velocity), 10);  // x, y, z of two vectors, v and v2 twice
    EXPECT_EQ(c.tally.count(Kind::Pressure), 1);   // densitydepth's b
    expect_same_particles_scaled(d / "ini.xml", d / "ini_x20.xml", d);
    const auto ma = surge::read_case_file((d / "orig_case/case.h5").string());
    const auto mb = surge::read_case_file((d / "scaled_case/case.h5").string());
    ASSERT_EQ(ma.particles.size(), mb.particles.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < ma.particles.size(); ++i)
        differ += std::fabs(ma.particles.rho[i] - mb.particles.rho[i]) > 1e-6f * ma.particles.rho[i];
    EXPECT_EQ(differ, 0u) << "densities differ between the scales";
}

// A floating's time lists (tests/gencase/cases/CaseFloatingImposed_Def.xml, its force file
// given inline): times x sqrt(S), velocities x sqrt(S), angular velocities / sqrt(S), forces
// x S^2 and torques x S^3 per metre in 2-D; "none" stays none. A list in a data file is
// refused: surge scale would otherwise copy its numbers unscaled.
TEST(Scale, FloatingTimeListsScaleAsTheirDimensions) {
    TempDir d;
    const fs::path src = surge::test::source_dir() / "tests/gencase/cases/CaseFloatingImposed_Def.xml";
    std::string xml = surge::test::read_file(src);
    const std::string file_form = "<linearforce file=\"CaseFloatingImposed_force.csv\" units_comment=\"N\" />";
    const auto at = xml.find(file_form);
    ASSERT_NE(at, std::string::npos);
    surge::test::write_file(d / "file_form.xml", xml);
    xml.replace(at, file_form.size(),
                "<linearforce><force time=\"0\" x=\"5\" y=\"0\" z=\"none\" /><force time=\"10\" x=\"5\" y=\"0\" z=\"0\" /></linearforce>");
    surge::test::write_file(d / "inline.xml", xml);
    const auto r = scale(d / "inline.xml", "20", d / "inline_x20.xml");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Compared c = compare_files(d / "inline.xml", d / "inline_x20.xml", 2);
    EXPECT_TRUE(c.tally.problems.empty()) << join(c.tally.problems);
    EXPECT_EQ(c.tally.count(Kind::Force), 6);    // two rows of x, y, z
    EXPECT_EQ(c.tally.count(Kind::Torque), 3);
    EXPECT_EQ(c.tally.count(Kind::AngVel), 3);
    EXPECT_EQ(c.tally.count(Kind::Velocity), 5);  // the towed body's x, z, x, z, x
    const std::string out = surge::test::read_file(d / "inline_x20.xml");
    EXPECT_NE(out.find("<vel time=\"0\" x=\"0\" z=\"none\""), std::string::npos);
    EXPECT_NE(out.find("<force time=\"0\" x=\"2000\" y=\"0\" z=\"none\""), std::string::npos);
    const auto refused = scale(d / "file_form.xml", "20", d / "file_form_x20.xml");
    EXPECT_NE(refused.exit_code, 0);
    EXPECT_NE(refused.output.find("<linearforce>: file=\"CaseFloatingImposed_force.csv\": surge scale does not rewrite "
                                  "this data file; give its rows inline (<force time="), std::string::npos) << refused.output;
    EXPECT_FALSE(fs::exists(d / "file_form_x20.xml"));
}

// execution/special/shifting (tests/gencase/cases/CaseShiftingZones_Def.xml): the zones'
// corners, edges and rotation axes are lengths; mode, coefficient, fsthreshold and the
// angle stay. The scaled case's zones are the original's at S times.
TEST(Scale, ShiftingZonesScaleAsLengths) {
    TempDir d;
    const fs::path src = surge::test::source_dir() / "tests/gencase/cases/CaseShiftingZones_Def.xml";
    const auto r = scale(src, "20", d / "sz_x20.xml");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Compared c = compare_files(src, d / "sz_x20.xml", 2);
    EXPECT_TRUE(c.tally.problems.empty()) << join(c.tally.problems);
    const auto a = surge::gencase::generate_case(src.string(), {});
    const auto b = surge::gencase::generate_case((d / "sz_x20.xml").string(), {});
    ASSERT_EQ(b.parameters.shifting_zones.size(), 2u);
    for (int k = 0; k < 2; ++k) {
        const auto& za = a.parameters.shifting_zones[k];
        const auto& zb = b.parameters.shifting_zones[k];
        EXPECT_NEAR((zb.origin - kS * za.origin).norm(), 0, 1e-9);
        EXPECT_NEAR((zb.ex - kS * za.ex).norm(), 0, 1e-9);
        EXPECT_NEAR((zb.ez - kS * za.ez).norm(), 0, 1e-9);
    }
    EXPECT_EQ(b.parameters.shift_tfs, a.parameters.shift_tfs);
}

// The wave examples: a regular and an irregular piston, a damping zone, swl gauges; a regular
// and an irregular flap.
TEST(Scale, WaveExamplesObeyTheRules) {
    TempDir d;
    for (const char* name : {"regular_waves2d.xml", "irregular_waves2d.xml", "flap_waves2d.xml"}) {
        const Compared c = compare_files(surge::test::example(name), scaled_example(name, d), 2);
        EXPECT_TRUE(c.tally.problems.empty()) << name << ":\n" << join(c.tally.problems);
        EXPECT_GE(c.tally.count(Kind::Length), 15) << name;
        EXPECT_GE(c.tally.count(Kind::Time), 4) << name;
        EXPECT_GE(c.tally.count(Kind::Freq), 1) << name;   // redumax
    }
    const fs::path flap = surge::test::source_dir() / "tests/gencase/cases/CaseFlap_Def.xml";
    const auto r = scale(flap, "20", d / "flap_x20.xml");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Compared c = compare_files(flap, d / "flap_x20.xml", 2);
    EXPECT_TRUE(c.tally.problems.empty()) << join(c.tally.problems);
    // Spot checks of the table on the regular flap: lengths x S, the period x sqrt(S).
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile((d / "flap_x20.xml").string().c_str()), tinyxml2::XML_SUCCESS);
    const XMLElement* f = doc.RootElement()->FirstChildElement("execution")->FirstChildElement("special")
                              ->FirstChildElement("wavepaddles")->FirstChildElement("flap");
    ASSERT_NE(f, nullptr);
    EXPECT_NEAR(f->FirstChildElement("variabledraft")->DoubleAttribute("value"), -0.4, 1e-12);
    EXPECT_NEAR(f->FirstChildElement("flapaxis0")->DoubleAttribute("x"), 1.7, 1e-12);
    EXPECT_NEAR(f->FirstChildElement("flapaxis1")->DoubleAttribute("y"), 20, 1e-12);
    EXPECT_NEAR(f->FirstChildElement("waveperiod")->DoubleAttribute("value"), 0.8 * std::sqrt(20.0), 1e-12);
}

TEST(Scale, HandWrittenCaseObeysTheRulesIn2D) {
    TempDir d;
    surge::test::write_file(d / "hand.xml", kHandXml);
    const auto r = scale(d / "hand.xml", "20", d / "hand_x20.xml");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Compared c = compare_files(d / "hand.xml", d / "hand_x20.xml", 2);
    EXPECT_TRUE(c.tally.problems.empty()) << join(c.tally.problems);
    for (Kind k : {Kind::Length, Kind::Time, Kind::Velocity, Kind::AngVel, Kind::Freq, Kind::Mass, Kind::Inertia,
                   Kind::DomainLength})
        EXPECT_GT(c.tally.count(k), 0) << "kind " << static_cast<int>(k) << " not met";
    // 2-D: massbody x S^2 = 5 x 400, inertia x S^4 = 0.02 x 160000 (spot checks of the table).
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile((d / "hand_x20.xml").string().c_str()), tinyxml2::XML_SUCCESS);
    const XMLElement* fl = doc.RootElement()->FirstChildElement("casedef")->FirstChildElement("floatings")
                               ->FirstChildElement("floating");
    EXPECT_NEAR(fl->FirstChildElement("massbody")->DoubleAttribute("value"), 2000, 1e-9);
    EXPECT_NEAR(fl->FirstChildElement("inertia")->DoubleAttribute("y"), 3200, 1e-9);
    // Laminar viscosity is kept and named as not scaling, in the comment and on stderr.
    EXPECT_NE(c.header.find("laminar viscosity Visco = 1e-06"), std::string::npos) << c.header;
    EXPECT_NE(c.header.find("Reynolds"), std::string::npos) << c.header;
    EXPECT_NE(r.output.find("not scaled:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("laminar viscosity"), std::string::npos) << r.output;
}

// ---- 3. bad input -----------------------------------------------------------------------

TEST(Scale, NonPositiveFactorIsAnError) {
    TempDir d;
    for (const char* s : {"0", "-2", "nan", "abc"}) {
        const auto r = scale(surge::test::example("flume2d_coarse.xml"), s, d / "out.xml");
        EXPECT_NE(r.exit_code, 0) << s;
        EXPECT_NE(r.output.find("S must be a positive finite number"), std::string::npos) << s << ": " << r.output;
        EXPECT_FALSE(fs::exists(d / "out.xml"));
    }
}

TEST(Scale, MissingFileIsAnError) {
    TempDir d;
    const auto r = scale(d / "nothing.xml", "2", d / "out.xml");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find((d / "nothing.xml").string() + ": file not found"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(d / "out.xml"));
}

TEST(Scale, UnknownNumbersAreErrorsNamingFileLineAndElement) {
    TempDir d;
    const std::string base = kHandXml;
    struct Bad {
        std::string after, insert, element, what, needle;  // needle: marks the offending line
    };
    const std::vector<Bad> bads = {
        // an unknown element with a number
        {"<mkconfig boundcount=\"240\" fluidcount=\"9\" />", "\n        <wavelength value=\"1.5\" />", "wavelength",
         "unknown element inside <casedef> carries a number", "<wavelength"},
        // a number deeper inside an unknown element
        {"<cflnumber value=\"0.2\" />", "\n            <extra><inner size=\"3\" /></extra>", "inner",
         "carries a number", "<inner"},
        // an unknown attribute with a number on a known element
        {"<massbody value=\"5\"", " radius=\"0.3\"", "massbody", "attribute radius=\"0.3\" carries a number", "radius="},
        // an unknown parameter key
        {"<parameter key=\"TimeMax\" value=\"1\" />", "\n            <parameter key=\"WaveLength\" value=\"2\" />",
         "parameter", "unknown parameter key \"WaveLength\"", "WaveLength"},
    };
    for (const Bad& b : bads) {
        std::string text = base;
        const auto at = text.find(b.after);
        ASSERT_NE(at, std::string::npos) << b.after;
        text.insert(at + b.after.size(), b.insert);
        const fs::path in = d / "bad.xml";
        surge::test::write_file(in, text);
        const auto r = scale(in, "2", d / "out.xml");
        EXPECT_NE(r.exit_code, 0) << b.element;
        const auto pos = text.find(b.needle);
        const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + pos, '\n'));
        const std::string where = in.string() + ":" + std::to_string(line) + ": <" + b.element + ">: ";
        EXPECT_NE(r.output.find(where), std::string::npos) << "expected " << where << " in: " << r.output;
        EXPECT_NE(r.output.find(b.what), std::string::npos) << r.output;
        EXPECT_FALSE(fs::exists(d / "out.xml")) << b.element;
    }
    // A purely textual unknown element or attribute is copied as it is.
    std::string text = base;
    text.insert(text.find("<casedef>") + 9, "\n        <note author=\"me\">see the report</note>");
    surge::test::write_file(d / "ok.xml", text);
    const auto r = scale(d / "ok.xml", "2", d / "out.xml");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile((d / "out.xml").string().c_str()), tinyxml2::XML_SUCCESS);
    const XMLElement* note = doc.RootElement()->FirstChildElement("casedef")->FirstChildElement("note");
    ASSERT_TRUE(note);
    EXPECT_STREQ(note->Attribute("author"), "me");
    EXPECT_STREQ(note->GetText(), "see the report");
}

namespace {
// kHandXml with `motions` added after its mvrectsinu segment.
std::string hand_xml_with_motions(const std::string& motions) {
    std::string text = kHandXml;
    const std::string anchor = "</mvrectsinu>";
    text.insert(text.find(anchor) + anchor.size(), motions);
    return text;
}

// The first objreal of a scaled case.
const XMLElement* objreal_of(const tinyxml2::XMLDocument& doc) {
    return doc.RootElement()->FirstChildElement("casedef")->FirstChildElement("motion")->FirstChildElement("objreal");
}
}  // namespace

// The other objreal motions (issue 16), scaled by S = 4: angular rates x 1/2, angular
// accelerations x 1/4 (1/T^2), axis and ref points x 4, durations x 2; the sinusoids'
// amplitudes and phases are angles, unchanged.
TEST(Scale, RotationAndCircleMotionsScaleAsTheirDimensions) {
    TempDir d;
    const std::string extra = R"(
                <mvrotace id="4" duration="0.5" next="5"><ace ang="8" /><velini ang="6" /><axisp1 x="0.1" y="-1" z="0.2" /><axisp2 x="0.1" y="1" z="0.2" /></mvrotace>
                <mvcirace id="5" duration="0.5" next="6"><ace ang="-4" /><ref x="0.3" y="0" z="0.1" /><axisp1 x="0.1" y="-1" z="0.2" /><axisp2 x="0.1" y="1" z="0.2" /></mvcirace>
                <mvcirsinu id="6" duration="1"><freq v="2" /><ampl v="30" /><phase v="45" /><ref x="0.3" y="0" z="0.1" /><axisp1 x="0.1" y="-1" z="0.2" /><axisp2 x="0.1" y="1" z="0.2" /></mvcirsinu>)";
    surge::test::write_file(d / "in.xml", hand_xml_with_motions(extra));
    const auto r = scale(d / "in.xml", "4", d / "out.xml");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile((d / "out.xml").string().c_str()), tinyxml2::XML_SUCCESS);
    const XMLElement* o = objreal_of(doc);
    const XMLElement* rotace = o->FirstChildElement("mvrotace");
    const XMLElement* cirace = o->FirstChildElement("mvcirace");
    const XMLElement* cirsinu = o->FirstChildElement("mvcirsinu");
    EXPECT_DOUBLE_EQ(rotace->DoubleAttribute("duration"), 1.0);
    EXPECT_DOUBLE_EQ(rotace->FirstChildElement("ace")->DoubleAttribute("ang"), 2.0);
    EXPECT_DOUBLE_EQ(rotace->FirstChildElement("velini")->DoubleAttribute("ang"), 3.0);
    EXPECT_DOUBLE_EQ(rotace->FirstChildElement("axisp1")->DoubleAttribute("z"), 0.8);
    EXPECT_DOUBLE_EQ(cirace->FirstChildElement("ace")->DoubleAttribute("ang"), -1.0);
    EXPECT_DOUBLE_EQ(cirace->FirstChildElement("ref")->DoubleAttribute("x"), 1.2);
    EXPECT_DOUBLE_EQ(cirsinu->FirstChildElement("freq")->DoubleAttribute("v"), 1.0);
    EXPECT_DOUBLE_EQ(cirsinu->FirstChildElement("ampl")->DoubleAttribute("v"), 30.0);
    EXPECT_DOUBLE_EQ(cirsinu->FirstChildElement("phase")->DoubleAttribute("v"), 45.0);
}


// File motions (mvrectfile, mvrotfile): the rows are rewritten scaled into a new file
// beside the output (times x sqrt(S), positions x S, angles kept), <file> points at it with
// its columns renumbered, and gencase reads the scaled case. S = 4: times x 2.
TEST(Scale, FileMotionsAreRewrittenScaled) {
    TempDir d;
    fs::create_directories(d / "data");
    fs::create_directories(d / "out");
    surge::test::write_file(d / "data/z_t.csv", "# z t\n0.01 0\n0.03,0.5\n0.02;1.0\n");
    surge::test::write_file(d / "data/rot.dat", "0 0\n1 15\n");
    const std::string text = hand_xml_with_motions(R"(
                <mvrectfile id="4" duration="1" next="5"><file name="data/z_t.csv" fields="2" fieldtime="1" fieldz="0" /></mvrectfile>
                <mvrotfile id="5" duration="1" anglesunits="degrees"><file name="data/rot.dat" /><axisp1 x="0.1" y="-1" z="0.2" /><axisp2 x="0.1" y="1" z="0.2" /></mvrotfile>)");
    surge::test::write_file(d / "in.xml", text);
    const auto r = scale(d / "in.xml", "4", d / "out/out.xml");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile((d / "out/out.xml").string().c_str()), tinyxml2::XML_SUCCESS);
    const XMLElement* o = objreal_of(doc);
    const XMLElement* rf = o->FirstChildElement("mvrectfile")->FirstChildElement("file");
    EXPECT_STREQ(rf->Attribute("name"), "z_t_scaled4.csv");
    EXPECT_EQ(rf->IntAttribute("fields"), 2);
    EXPECT_EQ(rf->IntAttribute("fieldtime"), 0);
    EXPECT_EQ(rf->IntAttribute("fieldz"), 1);
    EXPECT_DOUBLE_EQ(o->FirstChildElement("mvrectfile")->DoubleAttribute("duration"), 2.0);
    const XMLElement* rot = o->FirstChildElement("mvrotfile");
    EXPECT_STREQ(rot->FirstChildElement("file")->Attribute("name"), "rot_scaled4.dat");
    EXPECT_DOUBLE_EQ(rot->FirstChildElement("axisp1")->DoubleAttribute("z"), 0.8);
    // The rows, read back: time x 2, z x 4; angle kept.
    std::ifstream z(d / "out/z_t_scaled4.csv"), a(d / "out/rot_scaled4.dat");
    std::string line;
    std::getline(z, line);
    EXPECT_EQ(line.rfind("# surge scale S = 4", 0), 0u) << line;
    double t = 0, v = 0;
    const double want[3][2] = {{0, 0.04}, {1, 0.12}, {2, 0.08}};
    for (const auto& w : want) {
        ASSERT_TRUE(z >> t >> v);
        EXPECT_DOUBLE_EQ(t, w[0]);
        EXPECT_DOUBLE_EQ(v, w[1]);
    }
    std::getline(a, line);
    ASSERT_TRUE(a >> t >> v);
    ASSERT_TRUE(a >> t >> v);
    EXPECT_DOUBLE_EQ(t, 2.0);
    EXPECT_DOUBLE_EQ(v, 15.0);
    // gencase reads the scaled case and its files (found beside out.xml).
    const auto g = surge::test::run_surge("gencase '" + (d / "out/out.xml").string() + "' '" +
                                          (d / "out/case").string() + "' --quiet");
    EXPECT_EQ(g.exit_code, 0) << g.output;
    // A bad row is gencase's one-line error.
    surge::test::write_file(d / "data/bad.csv", "0.01 0\n0.03 zero\n");
    std::string bad = text;
    bad.replace(bad.find("data/z_t.csv"), 12, "data/bad.csv");
    surge::test::write_file(d / "bad.xml", bad);
    const auto f = scale(d / "bad.xml", "4", d / "out/out2.xml");
    EXPECT_NE(f.exit_code, 0);
    EXPECT_NE(f.output.find("bad.csv:2:"), std::string::npos) << f.output;
    EXPECT_FALSE(fs::exists(d / "out/out2.xml"));
    EXPECT_FALSE(fs::exists(d / "out/bad_scaled4.csv"));
    // A good file motion followed by an element surge scale refuses: no data file either,
    // since the files are written only once the whole case has scaled.
    fs::create_directories(d / "late");
    std::string late = text;
    ASSERT_LT(late.find("<mvrectfile"), late.find("</parameters>"));   // the bad one comes after
    late.insert(late.find("</parameters>"), "<parameter key=\"OddKey\" value=\"3\" />\n");
    surge::test::write_file(d / "late.xml", late);
    const auto l = scale(d / "late.xml", "4", d / "late/out.xml");
    EXPECT_NE(l.exit_code, 0);
    EXPECT_NE(l.output.find("unknown parameter key \"OddKey\""), std::string::npos) << l.output;
    EXPECT_TRUE(fs::is_empty(d / "late")) << "a data file was written for a case that failed";
    // A column outside fields is gencase's error, not a crash.
    std::string col = text;
    col.replace(col.find("fieldz=\"0\""), 10, "fieldz=\"5\"");
    surge::test::write_file(d / "col.xml", col);
    const auto c = scale(d / "col.xml", "4", d / "out/out3.xml");
    EXPECT_NE(c.exit_code, 0);
    EXPECT_NE(c.output.find("<file>: fieldz=5 is not a column of fields=2"), std::string::npos) << c.output;
}

// Chrono links (tests/gencase/cases/CaseChronoLinks_Def.xml, 2-D): every number obeys the
// rules (Froude: forces per metre x S^2, so N/m x S, N s/m x S^1.5, N m/rad x S^3,
// N m s/rad x S^3.5), and the scaled case has the same particles at S times the positions.
TEST(Scale, ChronoLinksScaleAsTheirUnits) {
    TempDir d;
    const fs::path links = surge::test::source_dir() / "tests/gencase/cases/CaseChronoLinks_Def.xml";
    const auto r = scale(links, "20", d / "links_x20.xml");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const Compared c = compare_files(links, d / "links_x20.xml", 2);
    EXPECT_TRUE(c.tally.problems.empty()) << join(c.tally.problems);
    for (Kind k : {Kind::Force, Kind::LinStiffness, Kind::LinDamping, Kind::TorStiffness, Kind::TorDamping})
        EXPECT_GT(c.tally.count(k), 0) << "kind " << static_cast<int>(k) << " not met";
    expect_same_particles_scaled(links, d / "links_x20.xml", d);
}

// mvpathfile: positions x S, times x sqrt(S), Euler angles kept, written as "time x z a1 a2
// a3" whatever the original's column order; the center scales as a length; gencase reads
// the result.
TEST(Scale, EulerFileMotionsAreRewrittenScaled) {
    TempDir d;
    fs::create_directories(d / "out");
    // columns: a1 a2 a3 x y z t (y not read)
    surge::test::write_file(d / "path.dat", "0 0 0 0.1 9 0.2 0\n0 15 0 0.3 9 0.1 1\n");
    const std::string text = hand_xml_with_motions(R"(
                <mvpathfile id="4" duration="1"><file name="path.dat" fields="7" fieldtime="6" fieldang1="0" fieldang2="1" fieldang3="2" fieldx="3" fieldz="5" />
                  <center x="0.1" y="0" z="0.2" /><movecenter value="false" /><axes value="XYZ" /></mvpathfile>)");
    surge::test::write_file(d / "in.xml", text);
    const auto r = scale(d / "in.xml", "4", d / "out/out.xml");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile((d / "out/out.xml").string().c_str()), tinyxml2::XML_SUCCESS);
    const XMLElement* pf = objreal_of(doc)->FirstChildElement("mvpathfile");
    const XMLElement* f = pf->FirstChildElement("file");
    EXPECT_STREQ(f->Attribute("name"), "path_scaled4.dat");
    EXPECT_EQ(f->IntAttribute("fields"), 6);
    EXPECT_EQ(f->IntAttribute("fieldtime"), 0);
    EXPECT_EQ(f->IntAttribute("fieldx"), 1);
    EXPECT_EQ(f->IntAttribute("fieldz"), 2);
    EXPECT_FALSE(f->Attribute("fieldy"));
    EXPECT_EQ(f->IntAttribute("fieldang1"), 3);
    EXPECT_EQ(f->IntAttribute("fieldang3"), 5);
    EXPECT_DOUBLE_EQ(pf->FirstChildElement("center")->DoubleAttribute("z"), 0.8);
    std::ifstream in(d / "out/path_scaled4.dat");
    std::string line;
    std::getline(in, line);
    EXPECT_NE(line.find("positions x 4, angles kept"), std::string::npos) << line;
    const double want[2][6] = {{0, 0.4, 0.8, 0, 0, 0}, {2, 1.2, 0.4, 0, 15, 0}};
    for (const auto& w : want)
        for (double v : w) {
            double got = -1;
            ASSERT_TRUE(in >> got);
            EXPECT_DOUBLE_EQ(got, v);
        }
    const auto g = surge::test::run_surge("gencase '" + (d / "out/out.xml").string() + "' '" + (d / "out/case").string() +
                                          "' --quiet");
    EXPECT_EQ(g.exit_code, 0) << g.output;
}

// Two motions reading different columns of one file get two scaled files; the same rows
// one file.
TEST(Scale, FileMotionsOfOneFileKeepTheirOwnColumns) {
    TempDir d;
    surge::test::write_file(d / "m.csv", "0 0.1 0.2\n1 0.3 0.4\n");
    const std::string text = hand_xml_with_motions(R"(
                <mvrectfile id="4" duration="1" next="5"><file name="m.csv" fields="3" fieldtime="0" fieldx="1" /></mvrectfile>
                <mvrectfile id="5" duration="1" next="6"><file name="m.csv" fields="3" fieldtime="0" fieldx="2" /></mvrectfile>
                <mvrectfile id="6" duration="1"><file name="m.csv" fields="3" fieldtime="0" fieldx="1" /></mvrectfile>)");
    surge::test::write_file(d / "in.xml", text);
    fs::create_directories(d / "o");
    const auto r = scale(d / "in.xml", "2", d / "o/out.xml");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile((d / "o/out.xml").string().c_str()), tinyxml2::XML_SUCCESS);
    std::vector<std::string> names;
    for (const XMLElement* k = objreal_of(doc)->FirstChildElement("mvrectfile"); k; k = k->NextSiblingElement("mvrectfile"))
        names.push_back(k->FirstChildElement("file")->Attribute("name"));
    ASSERT_EQ(names.size(), 3u);
    EXPECT_EQ(names[0], "m_scaled2.csv");
    EXPECT_EQ(names[1], "m_scaled2_2.csv");
    EXPECT_EQ(names[2], "m_scaled2.csv");
    std::ifstream a(d / "o/m_scaled2.csv"), b(d / "o/m_scaled2_2.csv");
    std::string line;
    double t = 0, x = 0;
    std::getline(a, line), std::getline(b, line);
    ASSERT_TRUE(a >> t >> x);
    EXPECT_DOUBLE_EQ(x, 0.2);   // column 1 x S
    ASSERT_TRUE(b >> t >> x);
    EXPECT_DOUBLE_EQ(x, 0.4);   // column 2 x S
}
