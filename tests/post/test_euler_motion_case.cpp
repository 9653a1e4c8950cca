// tests/gencase/cases/CaseEulerMotion_Def.xml (a block turned by mvrotadvfile, then carried
// by mvpathfile) in the default suite: gencase and 0.25 s of run. Every particle of the block
// stands where the two file motions put it, the rotations written out here from the
// elementary turns (intrinsic ZYX: Rz Ry Rx; extrinsic XYZ: Rz Ry Rx of the reversed
// angles) rather than through the solver's Euler functions, to 1e-6 m.
#include "solitary_wave_check.hpp"
#include "surge/core/case_model.hpp"
#include "surge/post/parts.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>

using namespace surge;

namespace {
Eigen::Matrix3d turn(const Vec3& axis, double deg) { return Eigen::AngleAxisd(deg * M_PI / 180, axis).toRotationMatrix(); }

// Where the motion puts the block's point r0 at time t (0.1 < t <= 0.3).
Vec3 expected(const Vec3& r0, double t) {
    const Vec3 c(0.56, 0.2, 0.24), x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
    // mvrotadvfile, 0-0.1 s: intrinsic ZYX to (20, -10, 5) deg about c.
    const Eigen::Matrix3d r1 = turn(z, 20) * turn(y, -10) * turn(x, 5);
    const Vec3 r = c + r1 * (r0 - c);
    // mvpathfile from 0.1 s, rows 0 and 0.2 s: path (0.04, -0.02, 0.06) m, extrinsic XYZ
    // (0.1, 0.2, -0.3) rad, the center travelling with the path.
    const double f = (t - 0.1) / 0.2, rad = 180 / M_PI;
    const Eigen::Matrix3d r2 = turn(z, -0.3 * f * rad) * turn(y, 0.2 * f * rad) * turn(x, 0.1 * f * rad);
    const Vec3 d = f * Vec3(0.04, -0.02, 0.06);
    return c + d + r2 * (r - c);
}
}  // namespace

TEST(EulerMotionCase, BlockFollowsTheTwoFileMotionsInAShortRun) {
    test::TempDir d;
    const auto c = test::gencase_and_run_file(d.path(), test::source_dir() / "tests/gencase/cases/CaseEulerMotion_Def.xml",
                                              "--tmax 0.25 --tout 0.25 --threads 1");
    const post::RunFolder run(c);
    ASSERT_EQ(run.part_files().size(), 2u);
    const post::Part first = run.read(0), last = run.read(1);
    ASSERT_GT(last.time, 0.2);
    std::map<std::uint32_t, Vec3> r0;
    for (std::size_t i = 0; i < first.size(); ++i)
        if (first.type[i] == ParticleType::Moving) r0[first.id[i]] = Vec3(first.pos[3 * i], first.pos[3 * i + 1], first.pos[3 * i + 2]);
    std::size_t n = 0;
    double moved = 0;
    for (std::size_t i = 0; i < last.size(); ++i) {
        if (last.type[i] != ParticleType::Moving) continue;
        const Vec3 got(last.pos[3 * i], last.pos[3 * i + 1], last.pos[3 * i + 2]);
        EXPECT_LE((got - expected(r0[last.id[i]], last.time)).norm(), 1e-6) << "particle " << last.id[i];
        moved = std::max(moved, (got - r0[last.id[i]]).norm());
        ++n;
    }
    EXPECT_EQ(n, 4u * 4u * 2u);   // lattice -0.1 + 0.04 k: x 0.5-0.62, y 0.14-0.26, z 0.22-0.26
    EXPECT_GT(moved, 0.03);
}
