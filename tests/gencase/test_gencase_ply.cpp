// drawfileply (GenCase's PLY meshes): an L-shaped block, its two L faces non-convex
// hexagons and its sides quads, written as ASCII and as binary PLY, draws exactly the
// lattice points that drawprism draws for the same L (the faces are cut into triangles by
// CGAL, right for non-convex ones); drawmove places it as for drawfilestl; an open
// surface, a missing file and GenCase's advanced (open-surface) mode are one-line errors
// naming the file, line and element.
#include "test_support.hpp"

#include "surge/core/errors.hpp"
#include "surge/gencase/gencase.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <tuple>

namespace {
using surge::test::TempDir;

// The L in x-z (counter-clockwise seen from +y), extruded from y = 0.1 to y = 0.2.
const double kL[6][2] = {{0.1, 0.1}, {0.3, 0.1}, {0.3, 0.15}, {0.15, 0.15}, {0.15, 0.3}, {0.1, 0.3}};

std::vector<std::array<double, 3>> l_vertices() {
    std::vector<std::array<double, 3>> v;
    for (double y : {0.1, 0.2})
        for (const auto& p : kL) v.push_back({p[0], y, p[1]});
    return v;
}
// Faces: the two L hexagons and six side quads (any orientation: the reader orients them).
std::vector<std::vector<int>> l_faces(bool open) {
    std::vector<std::vector<int>> f = {{5, 4, 3, 2, 1, 0}, {6, 7, 8, 9, 10, 11}};
    for (int i = 0; i < 6; ++i) f.push_back({i, (i + 1) % 6, 6 + (i + 1) % 6, 6 + i});
    if (open) f.pop_back();
    return f;
}

void write_ascii_ply(const std::filesystem::path& p, bool open = false) {
    const auto v = l_vertices();
    const auto f = l_faces(open);
    std::ofstream o(p);
    o << "ply\nformat ascii 1.0\ncomment an L block\nelement vertex " << v.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << f.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& q : v) o << q[0] << " " << q[1] << " " << q[2] << "\n";
    for (const auto& face : f) {
        o << face.size();
        for (int i : face) o << " " << i;
        o << "\n";
    }
}

void write_binary_ply(const std::filesystem::path& p) {
    const auto v = l_vertices();
    const auto f = l_faces(false);
    std::ofstream o(p, std::ios::binary);
    o << "ply\nformat binary_little_endian 1.0\nelement vertex " << v.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << f.size()
      << "\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& q : v) o.write(reinterpret_cast<const char*>(q.data()), 3 * sizeof(double));
    for (const auto& face : f) {
        const unsigned char n = static_cast<unsigned char>(face.size());
        o.write(reinterpret_cast<const char*>(&n), 1);
        for (int i : face) o.write(reinterpret_cast<const char*>(&i), sizeof(int));
    }
}

std::string case_xml(const std::string& body) {
    return R"(<?xml version="1.0" ?>
<case><casedef>
  <constantsdef><coefh value="1.0" /></constantsdef>
  <geometry>
    <definition dp="0.01"><pointmin x="0" y="0" z="0" /><pointmax x="0.6" y="0.3" z="0.4" /></definition>
    <commands><mainlist>
      <setmkfluid mk="0" />
      <drawbox><boxfill>solid</boxfill><point x="0.45" y="0.1" z="0" /><size x="0.1" y="0.1" z="0.1" /></drawbox>
      <setmkbound mk="3" />
)" + body + R"(
    </mainlist></commands>
  </geometry>
</casedef></case>
)";
}

std::set<std::tuple<long, long, long>> bound_points(const surge::CaseModel& m) {
    std::set<std::tuple<long, long, long>> s;
    for (std::size_t i = 0; i < m.particles.size(); ++i)
        if (m.particles.type[i] != surge::ParticleType::Fluid)
            s.insert({std::lround(m.particles.pos[3 * i] / m.dp), std::lround(m.particles.pos[3 * i + 1] / m.dp),
                      std::lround(m.particles.pos[3 * i + 2] / m.dp)});
    return s;
}

surge::CaseModel generate(const TempDir& d, const std::string& name, const std::string& body) {
    surge::test::write_file(d / name, case_xml(body));
    return surge::gencase::generate_case((d / name).string(), {});
}
}  // namespace

TEST(GencasePly, LBlockFromAsciiAndBinaryPlyIsThePrismsLattice) {
    TempDir d;
    write_ascii_ply(d / "l_ascii.ply");
    write_binary_ply(d / "l_binary.ply");
    // The same L by drawprism (base at y = 0.1, top at y = 0.2).
    std::string prism = "<drawprism>";
    for (double y : {0.1, 0.2})
        for (const auto& p : kL)
            prism += "<point x=\"" + std::to_string(p[0]) + "\" y=\"" + std::to_string(y) + "\" z=\"" + std::to_string(p[1]) + "\" />";
    prism += "</drawprism>";
    const auto ref = bound_points(generate(d, "prism.xml", prism));
    // 11 y-columns of the L's lattice points: 21 x 6 in the foot plus 6 x 15 in the stem.
    EXPECT_EQ(ref.size(), 11u * (21u * 6u + 6u * 15u));
    EXPECT_EQ(bound_points(generate(d, "ascii.xml", R"(<drawfileply file="l_ascii.ply" />)")), ref);
    EXPECT_EQ(bound_points(generate(d, "binary.xml", R"(<drawfileply file="l_binary.ply" />)")), ref);
    // drawmove places the mesh as for drawfilestl: every point moves by 5 dp along x.
    std::set<std::tuple<long, long, long>> moved;
    for (const auto& [x, y, z] : ref) moved.insert({x + 5, y, z});
    EXPECT_EQ(bound_points(generate(d, "moved.xml", R"(<drawfileply file="l_ascii.ply"><drawmove x="0.05" y="0" z="0" /></drawfileply>)")),
              moved);
}

TEST(GencasePly, OpenSurfaceAndMissingFileAreOneLineErrors) {
    TempDir d;
    write_ascii_ply(d / "open.ply", true);
    write_ascii_ply(d / "l.ply");
    for (const auto& [file, why] : {std::pair<std::string, std::string>{"open.ply", "is not a closed surface"},
                                    {"none.ply", "does not exist"},
                                    {"l.ply\" advanced=\"true", "open-surface mode"}}) {
        try {
            generate(d, "bad.xml", "<drawfileply file=\"" + file + "\" />");
            ADD_FAILURE() << file << " accepted";
        } catch (const surge::InputError& e) {
            const std::string w = e.what();
            EXPECT_NE(w.find("bad.xml:"), std::string::npos) << w;
            EXPECT_NE(w.find("drawfileply"), std::string::npos) << w;
            EXPECT_NE(w.find(file.substr(0, file.find('"'))), std::string::npos) << w;
            EXPECT_NE(w.find(why), std::string::npos) << w;
            EXPECT_EQ(w.find('\n'), std::string::npos) << w;
            EXPECT_GT(e.line(), 0);
        }
    }
}
