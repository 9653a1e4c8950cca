// Solitary-wave checks shared by the coarse flume test (tests/post) and the validation run
// (tests/validation): gencase + run of examples/flat_flume2d*.xml, then the crest height,
// celerity and profile of the wave from the in-run gauges x0.6 and x1.1 (0.5 m and 1.0 m in
// front of the piston face at rest, x = 0.1 m).
//
//  - eta = swlz - swlz(t = 0): the gauge is zeroed on the still water, as a lab
//    gauge is (this removes the offset of the 0.4 kernel-sum level from the real surface,
//    a fraction of dp);
//  - crest: the largest sample refined by the parabola through it and its neighbours
//    (height and time), so the 2 ms sampling does not limit the height;
//  - celerity: 0.5 m over the time between the two crests, each crest time t_c from the
//    least-squares sech² fit of the crest (post/crest_fit.hpp): the gauges' surface ripple
//    (±0.3 mm) moves the largest sample by ±10 ms, 2.4 % of the celerity, the fit by < 1 ms;
//  - profile: RMS over the samples with eta > 0.1 H at x = 0.6 of eta - H sech^2(k c (t - t_c)),
//    the Boussinesq profile of the target height H aligned on the measured crest time t_c.
#pragma once

#include "surge/post/crest_fit.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace surge::test {

struct GaugeSeries {
    std::vector<double> t, z;   // rows with a value only
};

// Rows up to t_end only: the flat flumes' incident wave has passed x = 1.1 m (eta < 0.1 H)
// by 1.70 s and its reflection from the end wall is back there at ~1.9 s, so records of
// longer runs (e.g. to 3 s for the timing of issue 4) are cut at 1.74 s, the examples' TimeMax.
inline constexpr double kIncidentWaveEnd = 1.74;

inline GaugeSeries read_gauge_csv(const std::filesystem::path& p, double t_end = kIncidentWaveEnd) {
    GaugeSeries g;
    std::ifstream in(p);
    std::string line;
    std::getline(in, line);   // header: time [s],swlx [m],swly [m],swlz [m]
    const auto cells = [](const std::string& l) {
        std::vector<std::string> c;
        std::stringstream ss(l);
        for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
        return c;
    };
    const std::vector<std::string> head = cells(line);
    const auto zcol = std::find(head.begin(), head.end(), "swlz [m]") - head.begin();
    EXPECT_LT(std::size_t(zcol), head.size()) << p << ": no swlz [m] column in '" << line << "'";
    while (std::getline(in, line)) {
        const std::vector<std::string> row = cells(line);
        if (row.size() <= std::size_t(zcol) || row[zcol].empty()) continue;
        if (std::stod(row[0]) > t_end * (1 + 1e-9)) break;
        g.t.push_back(std::stod(row[0]));
        g.z.push_back(std::stod(row[zcol]));
    }
    return g;
}

struct Crest {
    double t = 0, eta = 0;
};

inline Crest crest_of(const GaugeSeries& g, double still) {
    std::size_t im = 0;
    for (std::size_t i = 1; i < g.z.size(); ++i)
        if (g.z[i] > g.z[im]) im = i;
    Crest c{g.t[im], g.z[im] - still};
    if (im > 0 && im + 1 < g.z.size()) {
        // Parabola through three samples (uniform in time up to one step: use the actual t).
        const double t0 = g.t[im - 1], t1 = g.t[im], t2 = g.t[im + 1];
        const double y0 = g.z[im - 1], y1 = g.z[im], y2 = g.z[im + 1];
        const double d01 = (y1 - y0) / (t1 - t0), d12 = (y2 - y1) / (t2 - t1);
        const double a = (d12 - d01) / (t2 - t0);
        if (a < 0) {
            const double b = d01 - a * (t0 + t1);
            const double tv = -b / (2 * a);
            if (tv > t0 && tv < t2) {
                c.t = tv;
                c.eta = y1 + d01 * (tv - t1) + a * (tv - t0) * (tv - t1) - still;
            }
        }
    }
    return c;
}

struct SolitaryResult {
    double crest_error = 0;      // |eta_max - H| / H at x = 0.6
    double celerity = 0, celerity_theory = 0, celerity_error = 0;   // relative
    double rms_over_H = 0;       // profile RMS / H at x = 0.6
    int crest_samples = 0;
    double eta1 = 0, eta2 = 0, t1 = 0, t2 = 0;
};

inline SolitaryResult analyse_flat_flume(const std::filesystem::path& casedir) {
    const double h = 0.05, H = 0.025, g = 9.81;
    const GaugeSeries a = read_gauge_csv(casedir / "out/gauges/x0.6.csv");
    const GaugeSeries b = read_gauge_csv(casedir / "out/gauges/x1.1.csv");
    SolitaryResult r;
    if (a.z.size() < 10 || b.z.size() < 10) {
        ADD_FAILURE() << "gauge files too short";
        return r;
    }
    const Crest ca = crest_of(a, a.z.front()), cb = crest_of(b, b.z.front());
    auto fit = [](const GaugeSeries& g) {
        std::vector<double> eta(g.z.size());
        for (std::size_t i = 0; i < eta.size(); ++i) eta[i] = g.z[i] - g.z.front();
        return post::fit_solitary_crest(g.t, eta);
    };
    const post::CrestFit fa = fit(a), fb = fit(b);
    r.eta1 = ca.eta;
    r.eta2 = cb.eta;
    r.t1 = fa.time;
    r.t2 = fb.time;
    r.crest_error = std::abs(ca.eta - H) / H;
    r.celerity = 0.5 / (fb.time - fa.time);
    r.celerity_theory = std::sqrt(g * (h + H));
    r.celerity_error = std::abs(r.celerity - r.celerity_theory) / r.celerity_theory;
    const double k = std::sqrt(3 * H / (4 * h * h * h)), c = r.celerity_theory;
    double s2 = 0;
    for (std::size_t i = 0; i < a.z.size(); ++i) {
        const double eta = a.z[i] - a.z.front();
        if (eta <= 0.1 * H) continue;
        const double ch = std::cosh(k * c * (a.t[i] - fa.time));
        const double d = eta - H / (ch * ch);
        s2 += d * d;
        ++r.crest_samples;
    }
    r.rms_over_H = r.crest_samples ? std::sqrt(s2 / r.crest_samples) / H : 1e9;
    std::cout << "solitary wave, " << casedir.filename().string() << ": crest at x=0.6 "
              << ca.eta << " m (t = " << ca.t << " s), error " << 100 * r.crest_error
              << " % of H; crest at x=1.1 " << cb.eta << " m (t = " << cb.t << " s); fitted "
              << "crests " << fa.amplitude << " m at t = " << fa.time << " s (" << fa.samples
              << " samples, RMS " << fa.rms << " m), " << fb.amplitude << " m at t = "
              << fb.time << " s (" << fb.samples << ", " << fb.rms << " m); celerity "
              << r.celerity << " m/s vs " << r.celerity_theory << " (error "
              << 100 * r.celerity_error << " %); profile RMS " << 100 * r.rms_over_H
              << " % of H over " << r.crest_samples << " samples\n";
    return r;
}

// gencase + run of the case file `xml` into DIR/case; returns the case folder (fails the test
// on error).
inline std::filesystem::path gencase_and_run_file(const std::filesystem::path& dir,
                                                  const std::filesystem::path& xml,
                                                  const std::string& run_args) {
    const std::filesystem::path c = dir / "case";
    auto r = run_surge("gencase '" + xml.string() + "' '" + c.string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    r = run_surge("run '" + c.string() + "' --no-vtk " + run_args);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    const auto tail = r.output.size() > 600 ? r.output.substr(r.output.size() - 600) : r.output;
    std::cout << tail << "\n";
    return c;
}

// The same for an example (examples/NAME).
inline std::filesystem::path gencase_and_run(const std::filesystem::path& dir,
                                             const std::string& example_xml,
                                             const std::string& run_args) {
    return gencase_and_run_file(dir, example(example_xml), run_args);
}

// The finished run named by the environment variable `env` (to analyse an existing run), or
// else a fresh gencase + run of the example into `dir`.
inline std::filesystem::path reused_or_new_run(const char* env, const std::filesystem::path& dir,
                                               const std::string& example_xml,
                                               const std::string& run_args) {
    const char* reuse = std::getenv(env);
    return reuse && *reuse ? std::filesystem::path(reuse) : gencase_and_run(dir, example_xml, run_args);
}

// The three figures of a flat-flume analysis as test properties (in the ctest XML).
inline void record_solitary(const SolitaryResult& r) {
    ::testing::Test::RecordProperty("crest_error_pct", std::to_string(100 * r.crest_error));
    ::testing::Test::RecordProperty("celerity_error_pct", std::to_string(100 * r.celerity_error));
    ::testing::Test::RecordProperty("profile_rms_pct", std::to_string(100 * r.rms_over_H));
}

}  // namespace surge::test
