// Periodic domains in the case XML (DualSPHysics XPeriodicInc*, YPeriodicInc*, ...,
// XYPeriodic ...): what gencase reads and refuses, the period (the lattice extent plus
// dp), and mDBC normals that see the walls continue across the periodic edges.
#include "test_support.hpp"

#include "surge/core/errors.hpp"
#include "surge/gencase/gencase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace {
using surge::test::TempDir;

std::string poiseuille_xml() {
    std::ifstream in(surge::test::example("poiseuille2d.xml"));
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    const auto p = s.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    if (p != std::string::npos) s.replace(p, from.size(), to);
    return s;
}

surge::CaseModel generate(const TempDir& tmp, const std::string& xml) {
    const std::string path = (tmp / "case.xml").string();
    std::ofstream(path) << xml;
    return surge::gencase::generate_case(path, {});
}

std::string error_of(const TempDir& tmp, const std::string& xml) {
    try {
        generate(tmp, xml);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(GencasePeriodic, PeriodIsLatticeExtentPlusDpAndNormalsIgnoreTheSeam) {
    TempDir tmp;
    const surge::CaseModel m = generate(tmp, poiseuille_xml());
    const double dp = m.dp;
    EXPECT_EQ(m.parameters.periodic_x, 1);
    EXPECT_EQ(m.parameters.periodic_z, 0);
    // 20 lattice columns from x = 0: the period [-dp/2, 19.5 dp).
    EXPECT_NEAR(m.domain.min.x(), -0.5 * dp, 1e-12);
    EXPECT_NEAR(m.domain.max.x(), 19.5 * dp, 1e-12);
    // Every wall particle, the end columns included, points straight at the nearest face
    // of its grown wall (the channel side dp/2 beyond the layer next to the fluid, or the
    // outer side of the 4-layer solid): no x component, as in the middle of the domain.
    const auto& p = m.particles;
    std::size_t walls = 0, end_columns = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.type[i] == surge::ParticleType::Fluid) continue;
        ++walls;
        const double x = p.pos[3 * i], z = p.pos[3 * i + 2];
        end_columns += x < 0.5 * dp || x > 18.5 * dp;
        const double inner = z < 0.5e-3 ? 0.5 * dp : 40.5 * dp, outer = z < 0.5e-3 ? -3.5 * dp : 44.5 * dp;
        const double surface = std::fabs(inner - z) < std::fabs(outer - z) ? inner : outer;
        EXPECT_NEAR(p.normal[3 * i], 0.0, 1e-6 * dp) << "x = " << x << ", z = " << z;
        EXPECT_NEAR(p.normal[3 * i + 2], surface - z, 1e-6 * dp) << "x = " << x << ", z = " << z;
    }
    EXPECT_EQ(walls, 160u);
    EXPECT_EQ(end_columns, 16u);
}

TEST(GencasePeriodic, InactiveParametersAreLeftOut) {
    TempDir tmp;
    std::string xml = replaced(poiseuille_xml(), R"(key="XPeriodicIncY" value="0")",
                               R"(key="XPeriodicIncY" value="0" active="false")");
    xml = replaced(xml, R"(key="XPeriodicIncZ" value="0")", R"(key="XPeriodicIncZ" value="0" active="false")");
    const surge::CaseModel m = generate(tmp, xml);
    EXPECT_EQ(m.parameters.periodic_x, 0);
    // Not periodic: the domain grows by 2h beyond the particles again.
    EXPECT_NEAR(m.domain.min.x(), -2 * m.constants.h, 1e-12);
}

TEST(GencasePeriodic, TwoAxesAtOnce) {
    TempDir tmp;
    const std::string xml = replaced(poiseuille_xml(), R"(<parameter key="XPeriodicIncY" value="0" comment="periodic in x" />)",
                                     R"(<parameter key="XZPeriodic" value="0" />)");
    const surge::CaseModel m = generate(tmp, xml);
    EXPECT_EQ(m.parameters.periodic_x, 1);
    EXPECT_EQ(m.parameters.periodic_z, 1);
}

TEST(GencasePeriodic, RefusesIncrementsAlongPeriodicAxesAndYIn2D) {
    TempDir tmp;
    // Periodic in x and z, x moving along z: refused on the increment's line.
    std::string xml = replaced(poiseuille_xml(), R"(key="XPeriodicIncZ" value="0")", R"(key="XPeriodicIncZ" value="0.001")");
    xml = replaced(xml, R"(<parameter key="TimeMax")", R"(<parameter key="ZPeriodicIncX" value="0" /><parameter key="TimeMax")");
    const std::string inc = error_of(tmp, xml);
    EXPECT_NE(inc.find("case.xml:"), std::string::npos) << inc;
    EXPECT_NE(inc.find("XPeriodicIncZ"), std::string::npos) << inc;
    EXPECT_NE(inc.find("periodic itself"), std::string::npos) << inc;
    EXPECT_EQ(inc.find('\n'), std::string::npos) << inc;   // one line
    const std::string y2d = error_of(tmp, replaced(poiseuille_xml(), R"(key="XPeriodicIncY" value="0")",
                                                   R"(key="XPeriodicIncY" value="0.001")"));
    EXPECT_NE(y2d.find("XPeriodicIncY"), std::string::npos) << y2d;
    EXPECT_NE(y2d.find("has no y"), std::string::npos) << y2d;
    const std::string y = error_of(tmp, replaced(poiseuille_xml(), R"(key="XPeriodicIncZ" value="0")",
                                                 R"(key="YPeriodicIncZ" value="0")"));
    EXPECT_NE(y.find("cannot be periodic in y"), std::string::npos) << y;
}

// tests/gencase/cases/CaseInclinedPeriodic_Def.xml: a 1:10 bed periodic in x, moving 0.04 m
// along z per period. The increment is read, the lattice repeats across the seam, and the
// mDBC normals of the bed's top layers point normal to the bed in the end columns too: the
// bed's periodic images are moved by the increment, so it continues across the seam (an
// image moved by the period alone would stand 4 dp higher, its end face nearest there).
TEST(GencasePeriodic, IncrementIsReadAndTheBedContinuesAcrossTheSeam) {
    TempDir tmp;
    const surge::CaseModel m = surge::gencase::generate_case(
        (surge::test::source_dir() / "tests/gencase/cases/CaseInclinedPeriodic_Def.xml").string(), {});
    EXPECT_EQ(m.parameters.periodic_x, 1);
    EXPECT_EQ(m.parameters.periodic_z, 0);
    EXPECT_EQ(m.parameters.periodic_inc[0].z(), 0.04);
    EXPECT_EQ(m.parameters.periodic_inc[0].y(), 0.0);
    EXPECT_NEAR(m.domain.max.x() - m.domain.min.x(), 0.4, 1e-12);   // 40 columns of 0.01
    const auto& p = m.particles;
    const double dp = m.dp, k = std::sqrt(1.01);
    std::size_t fluid = 0, top = 0, end_columns = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double x = p.pos[3 * i], z = p.pos[3 * i + 2];
        const double below = -0.1 * x + 0.0005 - z;   // depth (along z) under the bed's top face
        if (p.type[i] == surge::ParticleType::Fluid) {
            ++fluid;
            continue;
        }
        if (below > 2 * dp) continue;   // the two layers next to the water
        ++top;
        end_columns += x < 0.5 * dp || x > 38.5 * dp;
        const double nx = p.normal[3 * i], nz = p.normal[3 * i + 2];
        const double len = std::hypot(nx, nz);
        ASSERT_GT(len, 0.0) << "x = " << x << ", z = " << z;
        // Along (0.1, 1)/sqrt(1.01), the bed's upward normal.
        EXPECT_NEAR(nx / len, 0.1 / k, 1e-6) << "x = " << x << ", z = " << z;
        EXPECT_NEAR(nz / len, 1.0 / k, 1e-6) << "x = " << x << ", z = " << z;
    }
    EXPECT_EQ(fluid, 400u);
    EXPECT_EQ(top, 80u);
    EXPECT_EQ(end_columns, 4u);
}
