// tests/gencase/cases/CaseNoCollision_Def.xml (a dense floating block resting on a dry bed,
// <chrono><collision activate="false" />) in the default suite: gencase and 0.2 s of run,
// with the case as written and with activate="true". Without contacts the block falls
// through the bed on the free-fall track z0 - g t^2 / 2 (no fluid within 2h of it, so no
// force but its weight); with them it stays on the bed.
#include "floating_run_check.hpp"

#include <gtest/gtest.h>

#include <fstream>

using namespace surge;

namespace {
std::map<double, std::pair<double, double>> run_block(const std::filesystem::path& dir, bool collisions) {
    std::string xml = test::slurp(test::source_dir() / "tests/gencase/cases/CaseNoCollision_Def.xml");
    if (collisions) {
        const std::string off = R"(<collision activate="false" />)";
        xml.replace(xml.rfind(off), off.size(), R"(<collision activate="true" />)");   // the element, not the comment
    }
    const auto file = dir / "CaseNoCollision_Def.xml";
    std::ofstream(file) << xml;
    const auto c = test::gencase_and_run_file(dir, file, "--tmax 0.2 --tout 0.05 --threads 1");
    return test::floating_centres(c);
}
}  // namespace

TEST(NoCollisionCase, BlockFallsThroughTheBedWithoutContactsAndRestsOnItWith) {
    const double g = 9.81;
    test::TempDir off_dir, on_dir;
    const auto off = run_block(off_dir.path(), false);
    const auto on = run_block(on_dir.path(), true);
    ASSERT_GE(off.size(), 5u);
    ASSERT_GE(on.size(), 5u);
    const double z0 = off.begin()->second.second;
    EXPECT_NEAR(z0, 0.04, 1e-9);   // centre of the 7 x 7 particles at z 0.01 ... 0.07
    for (const auto& [t, c] : off) {
        // Semi-implicit Euler with steps dt <= 2e-4 s lags the exact track by at most
        // g t dt / 2 = 2e-4 m at 0.2 s; 1e-3 m is a twentieth of the fall at 0.05 s.
        EXPECT_NEAR(c.second, z0 - 0.5 * g * t * t, 1e-3) << "t = " << t;
        EXPECT_NEAR(c.first, 0.13, 1e-9) << "t = " << t;   // straight down
    }
    EXPECT_GT(off.rbegin()->first, 0.19);
    // With contacts the bed holds it (ODE's allowed overlap is distancedp dp = 5 mm).
    for (const auto& [t, c] : on) EXPECT_NEAR(c.second, z0, 5e-3) << "t = " << t;
}
