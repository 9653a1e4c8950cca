// drawprism in face mode enclosing the water (issue 16): the way DualSPHysics users draw a
// flume with a beach. tests/gencase/cases/CaseFlumePrism_Def.xml: the polygon is the wet
// region (left wall x = 0, bed z = 0 to x = 4, 1:10 beach to (5, 0.1), end wall x = 5, lid
// z = 0.15), mask="1 | 2 | 7" hides the y caps and the lid, and the water is filled from a
// seed to z = 0.05, dp = 0.01, on a lattice through the origin. h = sqrt(2) dp (coefh 1,
// 2-D), so Surge draws n = 3 layers (2h <= n dp); GenCase draws the one at the faces.
#include "surge/core/errors.hpp"
#include "surge/gencase/gencase.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace {
namespace fs = std::filesystem;
using surge::ParticleType;

constexpr double kDp = 0.01;

fs::path case_file() { return surge::test::source_dir() / "tests/gencase/cases/CaseFlumePrism_Def.xml"; }

// The case text with each `from` replaced by `to` (each must occur once).
std::string variant(const std::vector<std::pair<std::string, std::string>>& edits) {
    std::string s = surge::test::read_file(case_file());
    for (const auto& [from, to] : edits) {
        const auto at = s.find(from);
        if (at == std::string::npos || s.find(from, at + 1) != std::string::npos)
            throw std::runtime_error("variant: \"" + from + "\" is not in the case exactly once");
        s.replace(at, from.size(), to);
    }
    return s;
}

surge::CaseModel gen(const std::string& xml, surge::gencase::GenStats* st = nullptr) {
    surge::test::TempDir d;
    surge::test::write_file(d / "c_Def.xml", xml);
    return surge::gencase::generate_case((d / "c_Def.xml").string(), {}, st);
}

surge::CaseModel gen_case() { return gen(surge::test::read_file(case_file())); }

std::string error_of(const std::string& xml) {
    try {
        gen(xml);
    } catch (const surge::InputError& e) {
        return e.what();
    }
    return "no error";
}

long lattice_index(double v) { return std::lround(v / kDp); }

// Lattice (i, k) of the particles of one type; the positions sit on the lattice.
std::set<std::pair<long, long>> points(const surge::CaseModel& m, bool boundary) {
    std::set<std::pair<long, long>> s;
    for (std::size_t i = 0; i < m.particles.size(); ++i) {
        const bool b = m.particles.type[i] != ParticleType::Fluid;
        if (b != boundary) continue;
        const double x = m.particles.pos[3 * i], z = m.particles.pos[3 * i + 2];
        EXPECT_NEAR(x, lattice_index(x) * kDp, 1e-9);
        EXPECT_NEAR(z, lattice_index(z) * kDp, 1e-9);
        s.insert({lattice_index(x), lattice_index(z)});
    }
    return s;
}

std::size_t fluid_count(const surge::CaseModel& m) {
    std::size_t n = 0;
    for (auto t : m.particles.type) n += t == ParticleType::Fluid;
    return n;
}

// Exact lattice count of the water. Rows z = j dp, j = 1..5 (the bed's layer takes j = 0,
// the fill box ends at z = 0.05). Flat part: columns x = 0.01 .. 3.99, 399 x 5 = 1995 (the
// left wall's layer takes x = 0). Beach (x = 4 + k dp, k = 0..50, surface z_s = k dp / 10):
// the point first inside the face, j = ceil(k / 10), is (j - k / 10) dp above it, and the
// layer is the points nearest the face, within dp/2 across the slope (0.5025 dp upright).
// With k mod 10 = 0 or 5..9 that point is the layer and the water is j + 1 .. 5: 1 + 11 + 21 +
// 31 + 41 = 105 over the beach. With k mod 10 = 1..4 it is 0.6-0.9 dp above the face: water,
// and the layer is the point below it, under the face: 4 more in each of the groups k =
// 1..4, 11..14, 21..24, 31..34 (at k = 41..44 that point is on the top row, no water above
// it to join: it stays wall). The polygon's wet area over dp^2 is 0.2125 / 1e-4 = 2125; 2116
// is 0.42 % short, within the 0.5 % (with the layer first inside each face, 2100:
// 1.2 % short).
constexpr std::size_t kWater = 1995 + 105 + 16;
constexpr double kWetAreaCells = 2125;

TEST(FacePrismFlume, WaterFillsTheWetPolygonToItsFullDepth) {
    surge::gencase::GenStats st;
    const auto m = gen(surge::test::read_file(case_file()), &st);
    EXPECT_EQ(fluid_count(m), kWater);
    EXPECT_NEAR(double(fluid_count(m)), kWetAreaCells, 0.005 * kWetAreaCells);
    // The log says where Surge differs from GenCase's one layer.
    bool noted = false;
    for (const auto& n : st.notes)
        noted = noted || n.find("drawprism (line 36): the water is inside this face-mode prism") != std::string::npos;
    EXPECT_TRUE(noted);
    // The void under the beach is outside the wet polygon: no "cut off from the seed" warning.
    EXPECT_TRUE(st.warnings.empty()) << st.warnings.front();
    const auto fluid = points(m, false);
    // The full depth at x = 2: rows z = 0.01 .. 0.05 (with the layers grown into the water,
    // as before this fix, the first fluid row was z = 0.03 and 4 dp of water were lost).
    for (long k = 1; k <= 5; ++k) EXPECT_TRUE(fluid.count({200, k})) << "z = " << k * kDp;
    EXPECT_FALSE(fluid.count({200, 0}));
    EXPECT_FALSE(fluid.count({200, 6}));
    // At the left wall the first water column is x = 0.01.
    EXPECT_TRUE(fluid.count({1, 1}));
    EXPECT_FALSE(fluid.count({0, 1}));
}

TEST(FacePrismFlume, BedLayerAtTheFaceAndTheExtraLayersOutside) {
    const auto m = gen_case();
    const auto bound = points(m, true);
    auto column = [&](long i) {
        std::vector<long> ks;
        for (const auto& [pi, pk] : bound)
            if (pi == i) ks.push_back(pk);
        return ks;
    };
    auto row = [&](long k) {
        std::vector<long> is;
        for (const auto& [pi, pk] : bound)
            if (pk == k) is.push_back(pi);
        return is;
    };
    // Flat bed at x = 2: the top layer at z = 0 (the polygon's face), two more below.
    EXPECT_EQ(column(200), (std::vector<long>{-2, -1, 0}));
    // Left wall at z = 0.1: x = 0 and two layers outside, x = -0.01 and -0.02.
    std::vector<long> at10 = row(10);
    ASSERT_GE(at10.size(), 3u);
    EXPECT_EQ(std::vector<long>(at10.begin(), at10.begin() + 3), (std::vector<long>{-2, -1, 0}));
    // End wall at z = 0.12: x = 5 and two layers outside.
    std::vector<long> at12 = row(12);
    ASSERT_EQ(at12.size(), 6u);  // three on each end wall
    EXPECT_EQ(std::vector<long>(at12.begin() + 3, at12.end()), (std::vector<long>{500, 501, 502}));
    // The beach at x = 4.2 (surface z = 0.02): its layer at the face is z = 0.02, the water
    // starts at z = 0.03; below the face the extra layers reach 2.5 dp across the slope
    // (z = 0.01 and 0.00, 1.0 and 2.0 dp under the face, 0.995 and 1.99 dp across it).
    EXPECT_EQ(column(420), (std::vector<long>{0, 1, 2}));
    // At x = 4.02 (surface z = 0.002) the point first inside the face, z = 0.01, is 0.8 dp
    // above it: water; the layer nearest the face is z = 0, 0.2 dp under it, and the two
    // more below (1.2 and 2.2 dp under the face, 1.19 and 2.19 dp across it).
    EXPECT_EQ(column(402), (std::vector<long>{-2, -1, 0}));
    EXPECT_TRUE(points(m, false).count({402, 1}));
    // The bed-beach corner is closed: x = 4, z = 0 and the two layers under it.
    EXPECT_EQ(column(400), (std::vector<long>{-2, -1, 0}));
}

TEST(FacePrismFlume, WallNormalsPointIntoTheWater) {
    // mDBC normals come from the wall's solids: outside the wet polygon now, so a bed
    // particle at depth d under the face points up to the wall surface dp/2 above the face.
    const auto m = gen_case();
    int seen = 0;
    for (std::size_t i = 0; i < m.particles.size(); ++i) {
        if (m.particles.type[i] == ParticleType::Fluid) continue;
        const double x = m.particles.pos[3 * i], z = m.particles.pos[3 * i + 2];
        if (std::abs(x - 2) > 1e-9) continue;
        const float* n = &m.particles.normal[3 * i];
        EXPECT_NEAR(n[0], 0, 1e-6);
        EXPECT_NEAR(n[2], -z + 0.5 * kDp, 1e-6) << "z = " << z;
        ++seen;
    }
    EXPECT_EQ(seen, 3);
}

// The same flume in 3-D, 0.1 m wide: the y caps (faces 1, 2) are its side walls, drawn;
// the mask hides only the lid. h = sqrt(3) dp: 4 layers.
std::string flume3d() {
    std::string s = surge::test::read_file(case_file());
    auto all = [&](const std::string& from, const std::string& to) {
        for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
    };
    all("y=\"-1\" z=", "y=\"0\" z=");
    all("y=\"1\" z=", "y=\"0.1\" z=");
    all("<pointmin x=\"-0.1\" y=\"0\"", "<pointmin x=\"-0.1\" y=\"-0.05\"");
    all("<pointmax x=\"5.1\" y=\"0\"", "<pointmax x=\"5.1\" y=\"0.15\"");
    all("<fillbox x=\"2\" y=\"0\"", "<fillbox x=\"2\" y=\"0.05\"");
    all("mask=\"1 | 2 | 7\"", "mask=\"7\"");
    return s;
}

TEST(FacePrismFlume, ThreeDimensionalFlumeWithItsSideWalls) {
    const auto m = gen(flume3d());
    ASSERT_EQ(m.dim, 3);
    // The 2-D count on each of the 9 rows y = 0.01 .. 0.09 (the side walls' layers at the
    // faces take y = 0 and 0.1).
    EXPECT_EQ(fluid_count(m), 9 * kWater);
    std::vector<long> side, bed;  // lattice y at (2, *, 0.03), lattice z at (2, 0.05, *)
    for (std::size_t i = 0; i < m.particles.size(); ++i) {
        if (m.particles.type[i] == ParticleType::Fluid) continue;
        const double x = m.particles.pos[3 * i], y = m.particles.pos[3 * i + 1], z = m.particles.pos[3 * i + 2];
        if (std::abs(x - 2) > 1e-9) continue;
        if (std::abs(z - 0.03) < 1e-9) side.push_back(lattice_index(y));
        if (std::abs(y - 0.05) < 1e-9) bed.push_back(lattice_index(z));
        // No lid between the walls.
        if (y > 1e-9 && y < 0.1 - 1e-9) {
            EXPECT_LE(z, 1e-9);
        }
    }
    std::sort(side.begin(), side.end());
    std::sort(bed.begin(), bed.end());
    EXPECT_EQ(side, (std::vector<long>{-3, -2, -1, 0, 10, 11, 12, 13}));
    EXPECT_EQ(bed, (std::vector<long>{-3, -2, -1, 0}));
}

TEST(FacePrismFlume, MaskHidesTheLid) {
    const auto m = gen_case();
    long top = -1000;
    for (const auto& [i, k] : points(m, true)) {
        top = std::max(top, k);
        // Nothing above the beach top (z = 0.1) between the end walls: no lid.
        if (i > 0 && i < 500) {
            EXPECT_LE(k, 10) << "boundary particle at x = " << i * kDp << ", z = " << k * kDp;
        }
    }
    EXPECT_EQ(top, 15);  // the walls end flush with the lid's line
    // Without face 7 in the mask the lid is drawn: a layer at z = 0.15, x = 0.01 .. 4.99.
    const auto lid = points(gen(variant({{"mask=\"1 | 2 | 7\"", "mask=\"1 | 2\""}})), true);
    std::size_t at_lid = 0;
    for (const auto& [i, k] : lid) at_lid += k == 15 && i > 0 && i < 500;
    EXPECT_EQ(at_lid, 499u);
}

TEST(FacePrismFlume, SeedRightAboveTheBedIsNotRefused) {
    // The seed on the first water row, z = 0.01 (inside the layers Surge used to grow
    // into the water, where the fill was refused as empty).
    const auto m = gen(variant({{"<fillbox x=\"2\" y=\"0\" z=\"0.03\">", "<fillbox x=\"2\" y=\"0\" z=\"0.01\">"}}));
    EXPECT_EQ(fluid_count(m), kWater);
}

TEST(FacePrismFlume, MaskFacesAreCheckedAndNamed) {
    const std::string bad = error_of(variant({{"mask=\"1 | 2 | 7\"", "mask=\"1 | two\""}}));
    EXPECT_NE(bad.find("c_Def.xml:36: <drawprism>: cannot read attribute mask=\"1 | two\""), std::string::npos) << bad;
    EXPECT_EQ(bad.find('\n'), std::string::npos) << bad;
    surge::gencase::GenStats st;
    gen(variant({{"mask=\"1 | 2 | 7\"", "mask=\"1 | 2 | 7 | 9\""}}), &st);
    bool warned = false;
    for (const auto& w : st.warnings)
        warned = warned || w.find("mask face 9 does not exist (this prism has faces 1..7)") != std::string::npos;
    EXPECT_TRUE(warned);
}

}  // namespace
