// `surge post energy`: the energy budget of a run (issue 6, acceptance 5).
//
// The weakly compressible SPH equations conserve kinetic + potential + elastic energy
// exactly in the continuum without viscosity (Monaghan 1992, Sec. 2.6); artificial
// viscosity and density diffusion can only take energy out. So:
//  - still tank (nothing moves but the relaxation of the start lattice): the sum stays
//    within 0.5 % of its initial value over 1 s;
//  - dam break: the sum never rises above its initial value by more than 0.1 % (time
//    integration error only) and ends below it (the surge dissipates).
#include "test_cases.hpp"
#include "test_support.hpp"

#include "surge/core/case_file.hpp"
#include "surge/post/csv_table.hpp"
#include "surge/post/energy.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace surge;
namespace fs = std::filesystem;

namespace {
std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

struct Budget {
    std::vector<double> t, ek, ep, ee, total;
};

Budget run_and_measure(const test::TempDir& d, const CaseModel& m) {
    const fs::path c = d / "case";
    fs::create_directories(c);
    write_case_file((c / kCaseFileName).string(), m);
    auto r = test::run_surge("run " + q(c) + " --no-vtk --threads 2");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    r = test::run_surge("post energy " + q(c) + " -o " + q(d / "energy.csv"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto t = post::read_csv_table(d / "energy.csv");
    Budget b;
    for (const auto& row : t.rows) {
        b.t.push_back(*row[t.column("time")]);
        b.ek.push_back(*row[t.column("fluid_kinetic")]);
        b.ep.push_back(*row[t.column("fluid_potential")]);
        b.ee.push_back(*row[t.column("fluid_elastic")]);
        b.total.push_back(*row[t.column("total")]);
    }
    return b;
}
}  // namespace

TEST(PostEnergy, TaitInternalEnergyIsTheIntegralOfPressureOverDensitySquared) {
    const double rho0 = 1000, gamma = 7, c0 = 30, b = c0 * c0 * rho0 / gamma;
    EXPECT_EQ(post::tait_internal_energy(rho0, rho0, b, gamma), 0.0);
    for (double rho : {960.0, 995.0, 1003.0, 1040.0}) {
        // Simpson's rule of p(r)/r^2 from rho0 to rho, 2000 intervals (error ~ 1e-13).
        const int n = 2000;
        const double hstep = (rho - rho0) / n;
        auto f = [&](double r) { return b * (std::pow(r / rho0, gamma) - 1) / (r * r); };
        double s = f(rho0) + f(rho);
        for (int i = 1; i < n; ++i) s += (i % 2 ? 4 : 2) * f(rho0 + i * hstep);
        const double exact = s * hstep / 3;
        const double e = post::tait_internal_energy(rho, rho0, b, gamma);
        EXPECT_NEAR(e, exact, 1e-9 * std::fabs(exact)) << rho;
        EXPECT_GT(e, 0.0) << "compression and expansion both store energy";
        // Small strains: e ~ c0^2 (rho/rho0 - 1)^2 / 2.
        const double s1 = rho / rho0 - 1;
        if (std::fabs(s1) < 0.005) {
            EXPECT_NEAR(e, 0.5 * c0 * c0 * s1 * s1, 0.02 * e);
        }
    }
}

TEST(PostEnergy, StillTankTotalStaysWithinHalfPercentOverOneSecond) {
    test::TempDir d;
    CaseModel m = test::still_tank_2d(0.4, 0.2, 0.01, 2);
    m.parameters.time_max = 1.0;
    m.parameters.time_out = 0.05;
    const Budget b = run_and_measure(d, m);
    ASSERT_EQ(b.t.size(), 21u);
    // The first part is the start state: at rest, potential m g z of the lattice.
    double ep0 = 0;
    for (std::size_t i = 0; i < m.particles.size(); ++i)
        if (m.particles.type[i] == ParticleType::Fluid)
            ep0 += double(m.particles.mass[i]) * 9.81 * m.particles.pos[3 * i + 2];
    EXPECT_EQ(b.ek[0], 0.0);
    EXPECT_NEAR(b.ep[0], ep0, 1e-9 * ep0);
    EXPECT_GT(b.ee[0], 0.0);   // hydrostatic compression
    double worst = 0;
    for (double e : b.total) worst = std::max(worst, std::fabs(e / b.total[0] - 1));
    std::cout << "still tank: total " << b.total[0] << " J/m at t = 0, worst relative change "
              << worst << " over 1 s\n";
    EXPECT_LT(worst, 0.005);
}

TEST(PostEnergy, DamBreakNeverGainsEnergy) {
    test::TempDir d;
    CaseModel m = test::dam_break_2d(0.1, 0.4, 0.25, 0.005);
    m.parameters.time_max = 0.6;
    m.parameters.time_out = 0.02;
    const Budget b = run_and_measure(d, m);
    ASSERT_EQ(b.t.size(), 31u);
    double worst = -1;
    for (double e : b.total) worst = std::max(worst, e / b.total[0] - 1);
    std::cout << "dam break: largest rise " << worst << ", end " << b.total.back() / b.total[0] - 1
              << " relative to the initial total " << b.total[0] << " J/m\n";
    EXPECT_LE(worst, 0.001);
    EXPECT_LT(b.total.back(), b.total[0]) << "the surge must dissipate energy";
    // The surge converts potential into kinetic energy: at t = 0.3 s it is moving fast.
    EXPECT_GT(b.ek[15], 0.05 * (b.ep[0] - b.ep[15]));
}
