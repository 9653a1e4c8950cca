// drawsphere and drawcylinder (issue 16): drawn from inscribed meshes within 0.12 % of the
// radius (round_meshes.cpp; the sphere's bound is checked below). What is checked is exact
// on the lattice: no particle lies outside the round solid, and every lattice site inside
// it by more than the mesh's deviation (1.2e-3 of the radius) is a particle; bodies get the
// mesh as their solid.
#include "surge/core/errors.hpp"
#include "surge/gencase/gencase.hpp"
#include "test_support.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace {
using surge::Vec3;

constexpr double kDp = 0.01;

// A case whose mainlist draws `body` (after setmkbound mk 1) and nothing else; 2-D when
// the definition's y span is 0.
std::string case_with(const std::string& body, bool planar, const std::string& extra = "") {
    const std::string y = planar ? R"(y="0")" : R"(y="-0.2")";
    const std::string y1 = planar ? R"(y="0")" : R"(y="0.2")";
    return R"(<?xml version="1.0" ?>
<case><casedef>
  <constantsdef><hswl value="0.1" auto="false" /></constantsdef>
  <mkconfig boundcount="240" fluidcount="9" />
  <geometry>
    <definition dp="0.01"><pointmin x="-0.2" )" + y + R"( z="-0.2" /><pointmax x="0.2" )" + y1 + R"( z="0.2" /></definition>
    <commands><mainlist>
      <setmkbound mk="1" />
      )" + body + R"(
    </mainlist></commands>
  </geometry>)" + extra + R"(
</casedef>
<execution><parameters><parameter key="TimeMax" value="1" /></parameters></execution>
</case>
)";
}

surge::CaseModel generate(const surge::test::TempDir& d, const std::string& xml) {
    surge::test::write_file(d / "c_Def.xml", xml);
    return surge::gencase::generate_case((d / "c_Def.xml").string(), {});
}

std::string error_of(const surge::test::TempDir& d, const std::string& xml) {
    try {
        generate(d, xml);
    } catch (const surge::InputError& e) {
        return e.what();
    }
    return "no error";
}

// Checks the particles against inside(p) (distance inside the solid, < 0 outside) on the
// lattice of the first particle: none outside by more than 1e-9, and every site of
// [-0.2, 0.2]^dim inside by more than `margin` present.
void expect_lattice_fill(const surge::CaseModel& m, bool planar, double margin,
                         const std::function<double(const Vec3&)>& inside) {
    ASSERT_GT(m.particles.size(), 0u);
    const Vec3 o = m.particles.position(0);
    std::size_t present = 0;
    for (std::size_t i = 0; i < m.particles.size(); ++i) {
        const Vec3 p = m.particles.position(i);
        EXPECT_GT(inside(p), -1e-9) << "particle outside at " << p.transpose();
        if (inside(p) > margin) ++present;
    }
    std::size_t expected = 0;
    const int n = 42;
    // The site of the particles' lattice nearest -0.2 along each axis, less one spacing.
    auto start = [&](double c) { return c - kDp * std::round((c + 0.2) / kDp) - kDp; };
    const Vec3 base(start(o.x()), planar ? o.y() : start(o.y()), start(o.z()));
    for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= (planar ? 0 : n); ++j)
            for (int k = 0; k <= n; ++k)
                if (inside(base + kDp * Vec3(i, j, k)) > margin) ++expected;
    EXPECT_GT(expected, 100u);
    EXPECT_EQ(present, expected);
}

}  // namespace

TEST(GencaseRound, SphereIn3DFillsItsBall) {
    surge::test::TempDir d;
    const Vec3 c(0.013, -0.004, 0.02);
    const double r = 0.105;
    const auto m = generate(d, case_with(R"(<drawsphere radius="0.105"><point x="0.013" y="-0.004" z="0.02" /></drawsphere>)", false));
    expect_lattice_fill(m, false, 1.2e-3 * r, [&](const Vec3& p) { return r - (p - c).norm(); });
    ASSERT_EQ(m.solids.size(), 1u);   // the mesh, for contacts
    EXPECT_EQ(m.solids[0].kind, "mesh");
    EXPECT_GT(m.solids[0].triangles.size(), 3u * 5000);
}

TEST(GencaseRound, CylinderIn3DFillsItsBarrel) {
    surge::test::TempDir d;
    // Axis from (-0.1, 0, -0.05) to (0.12, 0.03, 0.1), radius 0.06: tilted in all three axes.
    const Vec3 a(-0.1, 0, -0.05), b(0.12, 0.03, 0.1);
    const double r = 0.06;
    const auto m = generate(d, case_with(R"(<drawcylinder radius="0.06"><point x="-0.1" y="0" z="-0.05" /><point x="0.12" y="0.03" z="0.1" /></drawcylinder>)", false));
    const Vec3 n = (b - a).normalized();
    const double len = (b - a).norm();
    expect_lattice_fill(m, false, 1.2e-3 * r, [&](const Vec3& p) {
        const double s = (p - a).dot(n);
        const double rho = (p - a - s * n).norm();
        return std::min({r - rho, s, len - s});
    });
}

TEST(GencaseRound, In2DASphereIsADiscAndACylinderAlongYToo) {
    surge::test::TempDir d;
    const double r = 0.123;
    auto disc = [&](const Vec3& p) { return r - std::hypot(p.x() - 0.01, p.z() + 0.02); };
    const auto s = generate(d, case_with(R"(<drawsphere radius="0.123"><point x="0.01" y="0" z="-0.02" /></drawsphere>)", true));
    expect_lattice_fill(s, true, 1.2e-3 * r, disc);
    const auto c = generate(d, case_with(R"(<drawcylinder radius="0.123"><point x="0.01" y="-1" z="-0.02" /><point x="0.01" y="1" z="-0.02" /></drawcylinder>)", true));
    expect_lattice_fill(c, true, 1.2e-3 * r, disc);
    EXPECT_EQ(s.particles.size(), c.particles.size());
}

TEST(GencaseRound, In2DACylinderInThePlaneIsItsRectangle) {
    surge::test::TempDir d;
    const auto m = generate(d, case_with(R"(<drawcylinder radius="0.05"><point x="-0.15" y="0" z="0.01" /><point x="0.1" y="0" z="0.01" /></drawcylinder>)", true));
    expect_lattice_fill(m, true, 1.2e-3 * 0.05, [](const Vec3& p) {
        return std::min({0.05 - std::abs(p.z() - 0.01), p.x() + 0.15, 0.1 - p.x()});
    });
}

TEST(GencaseRound, AFloatingSphereCollidesAsItsMesh) {
    surge::test::TempDir d;
    const auto m = generate(d, case_with(R"(<drawsphere radius="0.05"><point x="0" y="0" z="0" /></drawsphere>)", false,
                                         R"(<floatings><floating mkbound="1"><massbody value="1" /></floating></floatings>)"));
    ASSERT_EQ(m.floatings.size(), 1u);
    ASSERT_EQ(m.solids.size(), 1u);
    EXPECT_EQ(m.solids[0].kind, "mesh");
    EXPECT_EQ(m.solids[0].mk, m.mkboundfirst + 1);
    // Inscribed: every vertex on the sphere, every triangle's plane within 0.12 % of the
    // radius from it (the margin the lattice checks above allow).
    const auto& v = m.solids[0].vertices;
    const auto& t = m.solids[0].triangles;
    auto at = [&](int i) { return Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]); };
    for (std::size_t i = 0; i + 2 < v.size(); i += 3) EXPECT_NEAR(Vec3(v[i], v[i + 1], v[i + 2]).norm(), 0.05, 1e-12);
    double nearest = 1;
    for (std::size_t i = 0; i + 2 < t.size(); i += 3) {
        const Vec3 a = at(t[i]), n = (at(t[i + 1]) - a).cross(at(t[i + 2]) - a).normalized();
        nearest = std::min(nearest, std::abs(n.dot(a)));
    }
    EXPECT_GT(nearest, 0.05 * (1 - 1.2e-3));
}

// drawpyramid: apex first, then a convex base (here a tilted plane quadrilateral). Its faces are
// planes, so the fill is exact: every lattice site inside it (by more than 1e-9) is a
// particle and none lies outside.
TEST(GencaseRound, PyramidFillsItsPolyhedron) {
    surge::test::TempDir d;
    // The base in the tilted plane z = -0.13 + 0.05 x + 0.02 y.
    std::vector<Vec3> base = {{-0.12, -0.11, 0}, {0.14, -0.105, 0}, {0.135, 0.12, 0}, {-0.115, 0.125, 0}};
    for (Vec3& b : base) b.z() = -0.13 + 0.05 * b.x() + 0.02 * b.y();
    const Vec3 apex(0.013, 0.021, 0.17);
    std::string xml = "<drawpyramid>";
    auto point = [](const Vec3& p) {
        return "<point x=\"" + std::to_string(p.x()) + "\" y=\"" + std::to_string(p.y()) + "\" z=\"" + std::to_string(p.z()) + "\" />";
    };
    xml += point(apex);
    for (const Vec3& b : base) xml += point(b);
    xml += "</drawpyramid>";
    const auto m = generate(d, case_with(xml, false));
    // Signed distance inside each face's plane, the normals pointing to the centroid.
    std::vector<std::pair<Vec3, Vec3>> planes;   // point, inward unit normal
    Vec3 centroid = apex;
    for (const Vec3& b : base) centroid += b;
    centroid /= 5;
    auto add = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
        Vec3 n = (b - a).cross(c - a).normalized();
        if (n.dot(centroid - a) < 0) n = -n;
        planes.push_back({a, n});
    };
    add(base[0], base[1], base[2]);
    for (int i = 0; i < 4; ++i) add(apex, base[i], base[(i + 1) % 4]);
    expect_lattice_fill(m, false, 1e-9, [&](const Vec3& p) {
        double inside = 1;
        for (const auto& [a, n] : planes) inside = std::min(inside, n.dot(p - a));
        return inside;
    });
    EXPECT_NE(error_of(d, case_with(R"(<setdrawmode mode="face" /><drawpyramid><point x="0" y="0" z="0.1" /><point x="0" y="0" z="0" /><point x="0.1" y="0" z="0" /><point x="0" y="0.1" z="0" /></drawpyramid>)", false))
                  .find("<drawpyramid>: face mode (setdrawmode face) is not drawn for pyramids"),
              std::string::npos);
    EXPECT_NE(error_of(d, case_with(R"(<drawpyramid><point x="0" y="0" z="0.1" /><point x="0" y="0" z="0" /><point x="0.1" y="0" z="0" /></drawpyramid>)", false))
                  .find("needs 4 or more <point>s"),
              std::string::npos);
}

TEST(GencaseRound, WhatSurgeDoesNotDrawIsRefusedOnItsLine) {
    surge::test::TempDir d;
    const std::string sph = R"(<drawsphere radius="0.05"><point x="0" y="0" z="0" /></drawsphere>)";
    EXPECT_NE(error_of(d, case_with(R"(<setdrawmode mode="face" />)" + sph, false))
                  .find("<drawsphere>: face mode (setdrawmode face) is not drawn for round solids"),
              std::string::npos);
    EXPECT_NE(error_of(d, case_with(R"(<drawcylinder radius="0.05" mask="1"><point x="0" y="0" z="0" /><point x="0" y="0" z="0.1" /></drawcylinder>)", false))
                  .find("<drawcylinder>: mask (hidden faces)"),
              std::string::npos);
    EXPECT_NE(error_of(d, case_with(R"(<drawsphere><point x="0" y="0" z="0" /></drawsphere>)", false))
                  .find("missing attribute radius"),
              std::string::npos);
    EXPECT_NE(error_of(d, case_with(R"(<drawcylinder radius="0.05"><point x="0" y="0" z="0" /></drawcylinder>)", false))
                  .find("needs two <point>s"),
              std::string::npos);
    EXPECT_NE(error_of(d, case_with(R"(<drawsphere radius="0.05"><point x="0" y="0" z="0" /><layers vdp="0,1" /></drawsphere>)", false))
                  .find("layers"),
              std::string::npos);
    const std::string e = error_of(d, case_with(R"(<drawsphere radius="-1"><point x="0" y="0" z="0" /></drawsphere>)", false));
    EXPECT_NE(e.find("c_Def.xml:9: <drawsphere>: radius must be > 0"), std::string::npos) << e;
}
