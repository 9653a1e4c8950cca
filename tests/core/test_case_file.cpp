// Round trip of the case file: what gencase writes is what the solver reads.
#include "surge/core/case_file.hpp"
#include "surge/core/errors.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace surge;

TEST(CaseFile, RoundTripKeepsParticlesAndConfig) {
    test::TempDir dir;
    CaseModel m;
    m.name = "roundtrip";
    m.dim = 2;
    m.dp = 0.01;
    m.constants.h = 0.0169;
    m.parameters.density_dt = 3;
    MotionGroup g;
    g.mkbounds = {10};
    MotionSegment s;
    s.kind = "mvrect";
    s.velocity = Vec3(0.1, 0, 0);
    g.segments.push_back(s);
    m.motions.push_back(g);
    m.particles.push_back(7, Vec3(0.1, 0, 0.2), Vec3(0, 0, 0), 1000.5f, 0.1f, ParticleType::Fluid,
                          1, Vec3(0, 0, 0));
    m.particles.push_back(8, Vec3(0.1, 0, -0.005), Vec3(0, 0, 0), 1000.f, 0.1f,
                          ParticleType::Fixed, 11, Vec3(0, 0, 0.005));
    const auto path = (dir / "case.h5").string();
    write_case_file(path, m);
    CaseModel r = read_case_file(path);
    EXPECT_EQ(r.name, "roundtrip");
    EXPECT_EQ(r.dim, 2);
    EXPECT_DOUBLE_EQ(r.constants.h, 0.0169);
    EXPECT_EQ(r.parameters.density_dt, 3);
    ASSERT_EQ(r.motions.size(), 1u);
    EXPECT_EQ(r.motions[0].segments[0].kind, "mvrect");
    ASSERT_EQ(r.particles.size(), 2u);
    EXPECT_EQ(r.particles.id[1], 8u);
    EXPECT_EQ(r.particles.type[1], ParticleType::Fixed);
    EXPECT_FLOAT_EQ(r.particles.rho[0], 1000.5f);
    EXPECT_DOUBLE_EQ(r.particles.pos[5], -0.005);
    EXPECT_FLOAT_EQ(r.particles.normal[5], 0.005f);
}

// A floating body's imposed velocity keeps its "none" components through case.h5 (JSON has
// no NaN: they are stored as null).
TEST(CaseFile, RoundTripKeepsAFloatingsTimeListsWithFreeComponents) {
    test::TempDir dir;
    CaseModel m;
    m.name = "series";
    FloatingBody b;
    b.mkbound = 3;
    b.linearvel.time = {0, 0.5};
    b.linearvel.value = {Vec3(0.1, std::nan(""), 0), Vec3(0.2, std::nan(""), -1)};
    b.angularforce.time = {1};
    b.angularforce.value = {Vec3(0, 2.5, 0)};
    m.floatings.push_back(b);
    m.particles.push_back(1, Vec3(0, 0, 0), Vec3(0, 0, 0), 1000.f, 0.1f, ParticleType::Fluid, 1, Vec3(0, 0, 0));
    const auto path = (dir / "case.h5").string();
    write_case_file(path, m);
    const CaseModel r = read_case_file(path);
    ASSERT_EQ(r.floatings.size(), 1u);
    const FloatingBody& f = r.floatings[0];
    ASSERT_EQ(f.linearvel.time.size(), 2u);
    EXPECT_EQ(f.linearvel.time[1], 0.5);
    EXPECT_EQ(f.linearvel.value[1].x(), 0.2);
    EXPECT_TRUE(std::isnan(f.linearvel.value[0].y()));
    EXPECT_EQ(f.linearvel.value[1].z(), -1.0);
    EXPECT_TRUE(f.angularvel.empty());
    EXPECT_TRUE(f.linearforce.empty());
    ASSERT_EQ(f.angularforce.value.size(), 1u);
    EXPECT_EQ(f.angularforce.value[0].y(), 2.5);
}

TEST(CaseFile, ForeignAndMissingFilesGiveOneLineErrors) {
    test::TempDir dir;
    EXPECT_THROW(read_case_file((dir / "nothing.h5").string()), RunError);
    test::write_file(dir / "text.h5", "not hdf5");
    try {
        read_case_file((dir / "text.h5").string());
        FAIL() << "expected an error";
    } catch (const RunError& e) {
        EXPECT_NE(std::string(e.what()).find("not an HDF5 file"), std::string::npos);
    }
    {
        h5::File f = h5::File::create((dir / "foreign.h5").string());
        f.set_attr("/", "format", std::string("something-else"));
        f.save();
    }
    try {
        read_case_file((dir / "foreign.h5").string());
        FAIL() << "expected an error";
    } catch (const RunError& e) {
        EXPECT_NE(std::string(e.what()).find("not a Surge case"), std::string::npos);
    }
}

namespace {
CaseModel small_case() {
    CaseModel m;
    m.name = "flips";
    m.dim = 2;
    m.dp = 0.01;
    m.constants.h = 0.0169;
    m.parameters.time_max = 1.5;
    for (std::uint32_t i = 0; i < 40; ++i)
        m.particles.push_back(i, Vec3(0.01 * i, 0, 0.02 * (i % 5)), Vec3(0.1 * i, 0, 0), 1000.f + i,
                              0.1f, i < 10 ? ParticleType::Fixed : ParticleType::Fluid, i < 10 ? 11 : 1,
                              Vec3(0, 0, i < 10 ? 1 : 0));
    return m;
}

bool same_case(const CaseModel& a, const CaseModel& b) {
    const ParticleArrays &p = a.particles, &q = b.particles;
    return config_to_json(a) == config_to_json(b) && p.id == q.id && p.pos == q.pos && p.vel == q.vel &&
           p.rho == q.rho && p.mass == q.mass && p.type == q.type && p.mk == q.mk && p.normal == q.normal;
}
}  // namespace

// Issue 17, item 13: before the checksum, 9 of 24 case.h5 files with a flipped byte ran as
// if nothing had happened. Now every flipped byte either gives one error naming the file
// or changes nothing that is read (the padding of the checksum header).
TEST(CaseFile, EveryFlippedByteIsDetectedOrChangesNothing) {
    test::TempDir dir;
    const CaseModel m = small_case();
    const auto path = dir / "case.h5", bad = dir / "flipped.h5";
    write_case_file(path.string(), m);
    const std::string bytes = test::read_file(path);
    int detected = 0, unchanged = 0;
    for (std::size_t k = 0; k < bytes.size(); k += 7) {
        std::string b = bytes;
        b[k] = static_cast<char>(~b[k]);
        test::write_file(bad, b);
        try {
            const CaseModel r = read_case_file(bad.string());
            if (same_case(m, r)) ++unchanged;
            else ADD_FAILURE() << "byte " << k << " of " << bytes.size() << " changed the case silently";
        } catch (const RunError& e) {
            ++detected;
            const std::string w = e.what();
            EXPECT_EQ(w.rfind(bad.string(), 0), 0u) << "byte " << k << ": " << w;
            EXPECT_EQ(w.find('\n'), std::string::npos) << w;
        } catch (const std::exception& e) {
            ADD_FAILURE() << "byte " << k << ": not a RunError: " << e.what();
        }
    }
    // Only the header's padding (bytes < 512) may be flipped without effect.
    EXPECT_LT(unchanged, 512 / 7 + 1);
    EXPECT_GT(detected, static_cast<int>(bytes.size() / 7) - 512 / 7 - 1);
}
