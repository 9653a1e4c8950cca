// tests/gencase/cases/CaseFlap_Def.xml (a flap hinged below the bed) in the default suite:
// gencase and 0.3 s of run, once as the regular-wave flap and once as the irregular-wave
// flap_spectrum. Every paddle particle stands where the turn about the hinge by
// atan(X(t) / l) puts it at the part's time (X from the paddle theory with the flap's transfer
// function, l = depth - variabledraft = 0.17 m), to the float precision of the part file, and
// the paddle has turned.
#include "solitary_wave_check.hpp"
#include "surge/post/parts.hpp"
#include "surge/solver/waves/flap_driver.hpp"
#include "surge/solver/waves/piston_regular.hpp"
#include "surge/solver/waves/piston_spectrum.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>

using namespace surge;

namespace {
// Runs the case (with `edits`) and checks the paddle against the theory's X at the last part.
void expect_flap_follows(const std::vector<std::pair<std::string, std::string>>& edits, bool spectrum) {
    test::TempDir d;
    std::string xml = test::read_file(test::source_dir() / "tests/gencase/cases/CaseFlap_Def.xml");
    for (const auto& [from, to] : edits) {
        ASSERT_NE(xml.find(from), std::string::npos) << from;
        xml.replace(xml.find(from), from.size(), to);
    }
    test::write_file(d / "case.xml", xml);
    const auto c = test::gencase_and_run_file(d.path(), d / "case.xml", "--tmax 0.3 --tout 0.3 --threads 1");
    const post::RunFolder run(c);
    ASSERT_EQ(run.part_files().size(), 2u);
    const post::Part first = run.read(0), last = run.read(1);
    const CaseModel& m = run.config();
    const solver::PaddleShape shape{true, -0.02};
    double x = 0;
    if (spectrum) {
        ASSERT_EQ(m.spectrum_flaps.size(), 1u);
        x = solver::irregular_paddle(m.spectrum_flaps[0].wave, 9.81, shape).displacement(last.time);
    } else {
        ASSERT_EQ(m.regular_flaps.size(), 1u);
        x = solver::regular_paddle(m.regular_flaps[0].wave, 9.81, shape).displacement(last.time);
    }
    ASSERT_GT(std::abs(x), 1e-4) << "the paddle has hardly moved by t = " << last.time;
    const Vec3 p0(0.085, 0, -0.02);
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(std::atan(x / 0.17), Vec3(0, 1, 0)).toRotationMatrix();
    std::map<std::uint32_t, Vec3> r0;
    for (std::size_t i = 0; i < first.size(); ++i)
        if (first.type[i] == ParticleType::Moving)
            r0[first.id[i]] = Vec3(first.pos[3 * i], first.pos[3 * i + 1], first.pos[3 * i + 2]);
    std::size_t n = 0;
    for (std::size_t i = 0; i < last.size(); ++i) {
        if (last.type[i] != ParticleType::Moving) continue;
        const Vec3 want = p0 + rot * (r0[last.id[i]] - p0);
        const Vec3 got(last.pos[3 * i], last.pos[3 * i + 1], last.pos[3 * i + 2]);
        EXPECT_LE((got - want).norm(), 1e-6) << "particle " << last.id[i];
        ++n;
    }
    EXPECT_EQ(n, 4u * 25u);
    EXPECT_EQ(r0.size(), 4u * 25u);
}
}  // namespace

TEST(FlapWavesCase, RegularFlapTurnsAsTheTheoryInAShortRun) { expect_flap_follows({}, false); }

TEST(FlapWavesCase, SpectrumFlapTurnsAsTheTheoryInAShortRun) {
    expect_flap_follows({{"<flap>", "<flap active=\"false\">"}, {"<flap_spectrum active=\"false\">", "<flap_spectrum>"}}, true);
}
