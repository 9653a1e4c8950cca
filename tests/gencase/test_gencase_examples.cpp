// Acceptance 2: particle counts of the examples.
//  - The 2-D dam break at dp = 0.005 gives exactly GenCase's 80,000 fluid particles: the
//    1 m x 2 m column drawn on the lattice from x = 0, z = 0 has 201 x 401 points, and the
//    tank's left wall and bed (drawn after it, as in DualSPHysics) take the first column
//    and row: 200 x 400.
//  - Every example's fluid count is within 0.5 % of its water area/dp^2 (volume/dp^3). Each
//    fluid particle stands for one dp^D cell, so the count times dp^D is the water
//    measured between the real wall surfaces (dp/2 beyond the outer wall particles); a
//    sloping bed drawn as a staircase of lattice points is where the two can differ.
#include "surge/gencase/gencase.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace {
using surge::ParticleType;

std::size_t count_of(const surge::CaseModel& m, ParticleType t) {
    std::size_t n = 0;
    for (const auto& i : m.mks)
        if (i.type == t) n += i.count;
    return n;
}

surge::CaseModel gen(const std::string& name) {
    return surge::gencase::generate_case(surge::test::example(name).string(), {});
}

// Water of the founding flume (piston face at x = 0.53, flat bed z = 0 to x = 1.65, then
// 1:10 up to the still-water line 0.05 m at x = 2.15), minus the submerged 1 cm boulder.
double flume_water(int dim) {
    const double area = (1.65 - 0.53) * 0.05 + 0.5 * 0.5 * 0.05;
    return dim == 2 ? area - 1e-4 : area * 0.1 - 1e-6;
}

void expect_fluid_near(const surge::CaseModel& m, double water) {
    const double expected = water / std::pow(m.dp, m.dim);
    const double got = static_cast<double>(count_of(m, ParticleType::Fluid));
    EXPECT_NEAR(got / expected, 1.0, 0.005) << m.name << ": " << got << " fluid particles, water/dp^D = " << expected;
}
}  // namespace

TEST(GencaseExamples, DamBreakHasExactly80000Fluid) {
    const auto m = gen("dambreak2d.xml");
    EXPECT_EQ(m.dim, 2);
    EXPECT_EQ(count_of(m, ParticleType::Fluid), 80000u);
    // Resolved constants (docs/design.md §3): h = coefh sqrt(2) dp, hswl = column height, c0 = 20 sqrt(g hswl).
    EXPECT_NEAR(m.constants.h, 1.2 * std::sqrt(2.0) * 0.005, 1e-12);
    EXPECT_NEAR(m.constants.hswl, 2.0 - 0.005, 1e-9);  // fluid z from dp to 2
    EXPECT_NEAR(m.constants.cs0, 20 * std::sqrt(9.81 * m.constants.hswl), 1e-9);
    EXPECT_NEAR(m.constants.b, m.constants.cs0 * m.constants.cs0 * 1000 / 7, 1e-6);
    EXPECT_NEAR(m.constants.massfluid, 1000 * 0.005 * 0.005, 1e-15);
    EXPECT_EQ(m.parameters.boundary, 1);
    EXPECT_EQ(m.parameters.density_dt, 3);
    EXPECT_NEAR(m.parameters.visco, 0.01, 0);
}

TEST(GencaseExamples, TankExamplesMatchWaterArea) {
    expect_fluid_near(gen("still_tank2d.xml"), 1.0 * 1.0);
    expect_fluid_near(gen("dambreak2d.xml"), 1.0 * 2.0);
    expect_fluid_near(gen("dambreak2d_small.xml"), 0.25 * 0.5);
    // The regular-wave flumes: 1.6 m x 0.1 m, 1.8 m x 0.148 m and 2.4 m x 0.1 m of water in
    // front of the paddle.
    expect_fluid_near(gen("regular_waves2d.xml"), 1.6 * 0.1);
    expect_fluid_near(gen("regular_waves2d_mild.xml"), 1.8 * 0.148);
    expect_fluid_near(gen("regular_waves2d_shallow.xml"), 2.4 * 0.1);
    expect_fluid_near(gen("flap_waves2d.xml"), 1.8 * 0.148);   // the same flume, with a flap
    // The irregular-wave flume: 2.4 m x 0.148 m.
    expect_fluid_near(gen("irregular_waves2d.xml"), 2.4 * 0.148);
}

TEST(GencaseExamples, FlumeExamplesMatchWaterVolume) {
    for (const char* name : {"flume2d.xml", "flume2d_coarse.xml", "flume3d_coarse.xml"}) {
        const auto m = gen(name);
        expect_fluid_near(m, flume_water(m.dim));
        // One piston (moving), one boulder (floating), fixed walls and slope.
        EXPECT_GT(count_of(m, ParticleType::Moving), 0u) << name;
        ASSERT_EQ(m.floatings.size(), 1u) << name;
        EXPECT_EQ(m.floatings[0].particle_count, count_of(m, ParticleType::Floating)) << name;
        EXPECT_NEAR(m.floatings[0].mass, 2015 * std::pow(0.01, m.dim), 1e-12) << name;
        EXPECT_NEAR(m.floatings[0].kfric, 0.6, 0) << name;
        ASSERT_EQ(m.pistons.size(), 1u);
        EXPECT_NEAR(m.pistons[0].waveheight, 0.025, 0);
        EXPECT_NEAR(m.pistons[0].depth, 0.05, 0);
        ASSERT_EQ(m.gauges.size(), 1u);
        EXPECT_NEAR(m.gauges[0].point0.x(), 1.03, 0);
        // The water lies in front of the piston, above the bed and the slope (the seed
        // fill cannot leak under the slope's layers), below the still-water line.
        for (std::size_t i = 0; i < m.particles.size(); ++i) {
            if (m.particles.type[i] != ParticleType::Fluid) continue;
            const double x = m.particles.pos[3 * i], z = m.particles.pos[3 * i + 2];
            ASSERT_GT(x, 0.53) << name;
            ASSERT_GT(z, std::max(0.0, (x - 1.65) / 10) - m.dp / 2) << name << " x " << x;
            ASSERT_LT(z, 0.05) << name;
        }
    }
}

// The fine 3-D flume (9 million particles, 3.5 million fluid; ~15 s, ~1.3 GB).
TEST(GencaseExamples, Flume3dFineMatchesWaterVolume) {
    expect_fluid_near(gen("flume3d.xml"), flume_water(3));
}

TEST(GencaseExamples, HydrostaticDensityAndIdsInOrder) {
    const auto m = gen("still_tank2d.xml");
    const auto& p = m.particles;
    const auto& c = m.constants;
    double ztop = -1;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.type[i] == ParticleType::Fluid) ztop = std::max(ztop, p.pos[3 * i + 2]);
    int last_type = -1;
    for (std::size_t i = 0; i < p.size(); ++i) {
        ASSERT_EQ(p.id[i], i);
        ASSERT_GE(static_cast<int>(p.type[i]), last_type);  // fixed, moving, floating, fluid
        last_type = static_cast<int>(p.type[i]);
        const double z = p.pos[3 * i + 2];
        const double expected = p.type[i] == ParticleType::Fluid
                                    ? c.rhop0 * std::pow(1 + c.rhop0 * 9.81 * (ztop - z) / c.b, 1 / c.gamma)
                                    : c.rhop0;
        ASSERT_NEAR(p.rho[i], expected, 1e-4 * expected);  // float storage
    }
}

// setdrawmode face on the slope prism: exactly n layers (2h <= n dp) under its exposed
// top in every lattice column, nothing along its base (on the bed) or inside.
TEST(GencaseExamples, SlopeDrawnAsLayersUnderItsExposedFace) {
    const auto m = gen("flume2d_coarse.xml");
    const int layers = static_cast<int>(std::ceil(2 * m.constants.h / m.dp - 1e-9));
    std::map<long, int> per_column;
    for (std::size_t i = 0; i < m.particles.size(); ++i)
        if (m.particles.mk[i] == m.mkboundfirst + 1) ++per_column[std::lround((m.particles.pos[3 * i] + m.dp / 2) / m.dp)];  // lattice x = -dp/2 + i dp
    int checked = 0;
    for (const auto& [col, n] : per_column) {
        const double x = col * m.dp - m.dp / 2;
        if (x < 1.75 || x > 2.9) continue;  // where the prism is thicker than the layers, away from the end wall
        EXPECT_EQ(n, layers) << "column x = " << x;
        ++checked;
    }
    EXPECT_GT(checked, 400);
}
