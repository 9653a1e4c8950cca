// `surge campaign` end to end with the fake tools of fake_surge.sh (SURGE_EXE): the cases it
// runs, results.csv, reruns that skip finished cases, failures reported with their logs.
// The fake gives X_b = 2.0 S m, dx = 0.05 m, wall_seconds 1.5 (see the script).
#include "surge/campaign/engine.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using surge::test::TempDir;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream ss(text);
    std::string l;
    while (std::getline(ss, l)) out.push_back(l);
    return out;
}

std::size_t count_lines(const fs::path& p) { return fs::exists(p) ? lines(slurp(p)).size() : 0; }

const char* kHeader = "boulder,scale,xb0_over_xb,xb0 [m],displacement [m],displacement_over_S [m],mode,wall_time [s]";

// A campaign folder with its study (2 scales x 2 boulders x 2 positions = 8 boulder cases)
// and the fake tools switched on for this process and its children.
class Campaign : public ::testing::Test {
protected:
    TempDir tmp;
    fs::path study = tmp / "study.xml", dir = tmp / "out", calls = tmp / "calls.log";

    void SetUp() override {
        write_study("<positions ratios=\"0.95 1.0\"/>", "<run breaking_tmax=\"3\" boulder_tmax=\"2\"/>");
        setenv("SURGE_EXE", (surge::test::source_dir() / "tests" / "campaign" / "fake_surge.sh").c_str(), 1);
        setenv("FAKE_SURGE_LOG", calls.c_str(), 1);
        unsetenv("FAKE_SURGE_FAIL");
    }
    void TearDown() override {
        unsetenv("SURGE_EXE");
        unsetenv("FAKE_SURGE_LOG");
        unsetenv("FAKE_SURGE_FAIL");
    }
    void write_study(const std::string& positions, const std::string& run) {
        surge::test::write_file(
            study, "<study name=\"t\">\n<basecase file=\"" + surge::test::example("flume2d_coarse.xml").string() +
                       "\"/>\n<slope toex=\"1.65\" toez=\"0\" gradient=\"0.1\"/>\n"
                       "<boulder name=\"B111\" length=\"0.01\" width=\"0.01\" height=\"0.01\" density=\"2015\" kfric=\"0.6\"/>\n"
                       "<boulder name=\"B112\" length=\"0.01\" width=\"0.01\" height=\"0.02\" density=\"2015\" kfric=\"0.6\"/>\n" +
                       positions + "\n<scales values=\"1 20\"/>\n" + run + "\n</study>\n");
    }
    surge::test::CommandResult campaign(const std::string& extra = "") {
        return surge::test::run_surge("campaign " + study.string() + " -o " + dir.string() + " --no-plot " + extra);
    }
    // The results.csv row of a boulder, scale and ratio (cells), empty when absent.
    std::vector<std::string> row(const std::string& b, const std::string& s, const std::string& r) {
        for (const std::string& l : lines(slurp(dir / "results.csv"))) {
            std::vector<std::string> cells;
            std::stringstream ss(l);
            std::string c;
            while (std::getline(ss, c, ',')) cells.push_back(c);
            if (cells.size() == 8 && cells[0] == b && cells[1] == s && cells[2] == r) return cells;
        }
        return {};
    }
};

}  // namespace

TEST_F(Campaign, RunsEveryCaseAndWritesResults) {
    const auto r = campaign();
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto csv = lines(slurp(dir / "results.csv"));
    ASSERT_EQ(csv.size(), 9u) << slurp(dir / "results.csv");
    EXPECT_EQ(csv[0], kHeader);
    // X_B0 = 0.95 x X_b = 0.95 x 40 m at scale 20; displacement 0.05 m, / S = 0.0025 m.
    EXPECT_EQ(row("B111", "20", "0.95"), (std::vector<std::string>{"B111", "20", "0.95", "38", "0.05", "0.0025", "sliding", "1.5"}));
    EXPECT_EQ(row("B112", "1", "1"), (std::vector<std::string>{"B112", "1", "1", "2", "0.05", "0.05", "sliding", "1.5"}));
    // Breaking run: tmax 3 s x sqrt(S); boulder: 2 s x sqrt(20) = 8.94427191 s; all cores for one job.
    const int threads = surge::campaign::available_cores();
    EXPECT_EQ(slurp(dir / "scale_20" / "breaking" / "case" / "run_args"),
              "--threads " + std::to_string(threads) + " --no-vtk --tmax 13.41640786\n");
    EXPECT_EQ(slurp(dir / "scale_20" / "B111_r0.95" / "case" / "run_args"),
              "--threads " + std::to_string(threads) + " --no-vtk --tmax 8.94427191\n");
    // The scale-20 base came from `surge scale`, the scale-1 base is the study's own.
    EXPECT_NE(slurp(calls).find("scale " + surge::test::example("flume2d_coarse.xml").string() + " 20 -o"), std::string::npos);
    EXPECT_EQ(slurp(calls).find(" 1 -o"), std::string::npos);
    // The breaking case has no body; the boulder case's body has the scaled mass (x 20^2 in 2-D).
    EXPECT_EQ(slurp(dir / "scale_1" / "breaking" / "case.xml").find("<floating "), std::string::npos);
    EXPECT_NE(slurp(dir / "scale_20" / "B112_r1" / "case.xml").find("<massbody value=\"161.2\""), std::string::npos);
    for (const char* id : {"scale_1/breaking", "scale_20/B112_r1"}) {
        EXPECT_TRUE(fs::exists(dir / id / "DONE")) << id;
        EXPECT_FALSE(fs::exists(dir / id / "RUNNING")) << id;
    }
    EXPECT_NE(r.output.find("campaign: scale_20/B112_r1"), std::string::npos) << r.output;
}

TEST_F(Campaign, RerunSkipsFinishedCases) {
    ASSERT_EQ(campaign().exit_code, 0);
    const std::size_t first = count_lines(calls);
    EXPECT_EQ(first, 2u * 3 + 1 + 8u * 3);  // breaking: gencase, run, post (+ scale at 20); boulder: 3
    const auto again = campaign();
    ASSERT_EQ(again.exit_code, 0) << again.output;
    EXPECT_EQ(count_lines(calls), first) << "nothing should run again";
    EXPECT_NE(again.output.find("10 cases (10 already done)"), std::string::npos) << again.output;
    EXPECT_EQ(lines(slurp(dir / "results.csv")).size(), 9u);

    // A case whose output went missing runs again, alone.
    fs::remove(dir / "scale_1" / "B111_r1" / "floating_summary.csv");
    ASSERT_EQ(campaign().exit_code, 0);
    EXPECT_EQ(count_lines(calls), first + 3);

    // A changed boulder run time: the boulder cases run again, the breaking cases do not.
    write_study("<positions ratios=\"0.95 1.0\"/>", "<run breaking_tmax=\"3\" boulder_tmax=\"2.5\"/>");
    ASSERT_EQ(campaign().exit_code, 0);
    EXPECT_EQ(count_lines(calls), first + 3 + 8u * 3);
}

TEST_F(Campaign, FailingCaseIsReportedWithItsLogWhileOthersFinish) {
    setenv("FAKE_SURGE_FAIL", "scale_1/B112_r1/", 1);
    const auto r = campaign("--jobs 2");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    const fs::path log = dir / "scale_1" / "B112_r1" / "case.log";
    EXPECT_NE(r.output.find("campaign:   scale_1/B112_r1: surge run exited with status 3 (log: " + log.string() + ")"),
              std::string::npos) << r.output;
    EXPECT_NE(slurp(log).find("fake run: blow-up"), std::string::npos);
    EXPECT_TRUE(fs::exists(dir / "scale_1" / "B112_r1" / "FAILED"));
    EXPECT_FALSE(fs::exists(dir / "scale_1" / "B112_r1" / "DONE"));
    const auto csv = lines(slurp(dir / "results.csv"));
    EXPECT_EQ(csv.size(), 8u);  // the 7 others
    EXPECT_TRUE(row("B112", "1", "1").empty());
    EXPECT_FALSE(row("B112", "20", "1").empty());
    // Fixed: the rerun runs that case only.
    unsetenv("FAKE_SURGE_FAIL");
    const std::size_t before = count_lines(calls);
    ASSERT_EQ(campaign("--jobs 2").exit_code, 0);
    EXPECT_EQ(count_lines(calls), before + 3);
    EXPECT_EQ(lines(slurp(dir / "results.csv")).size(), 9u);
}

TEST_F(Campaign, FailedBreakingCaseFailsItsBoulderCasesOnly) {
    setenv("FAKE_SURGE_FAIL", "scale_20/breaking/", 1);
    const auto r = campaign();
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("scale_20/B111_r0.95: not run: its breaking case scale_20/breaking failed"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("5 of 10 cases failed"), std::string::npos) << r.output;
    EXPECT_EQ(lines(slurp(dir / "results.csv")).size(), 5u);  // scale 1's four
    EXPECT_EQ(slurp(calls).find("scale_20/B111"), std::string::npos) << "scale 20 boulders must not run";
}

TEST_F(Campaign, DryRunRunsNothing) {
    const auto r = campaign("--dry-run");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(count_lines(calls), 0u);
    EXPECT_FALSE(fs::exists(dir));
    EXPECT_NE(r.output.find("scale_20/B112_r0.95 (pending)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(" run " + (dir / "scale_20" / "B112_r0.95" / "case").string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("--tmax 8.94427191"), std::string::npos) << r.output;
}

// --jobs N: each case gets max(1, cores / N) threads, so threads never exceed the cores.
TEST_F(Campaign, JobsShareTheCores) {
    ASSERT_EQ(campaign("--jobs 4").exit_code, 0);
    const int expected = std::max(1, surge::campaign::available_cores() / 4);
    EXPECT_EQ(slurp(dir / "scale_1" / "B111_r1" / "case" / "run_args").rfind("--threads " + std::to_string(expected) + " ", 0), 0u);
}

TEST_F(Campaign, OffsetsAreScaled) {
    write_study("<positions offsets=\"0.1\"/>", "");
    ASSERT_EQ(campaign().exit_code, 0);
    // X_B0 = X_b + 0.1 S = 40 + 2 m at scale 20: X_B0 / X_b = 1.05. No tmax: the case's own.
    EXPECT_EQ(row("B111", "20", "1.05"), (std::vector<std::string>{"B111", "20", "1.05", "42", "0.05", "0.0025", "sliding", "1.5"}));
    EXPECT_EQ(slurp(dir / "scale_1" / "breaking" / "case" / "run_args").find("--tmax"), std::string::npos);
    EXPECT_TRUE(fs::exists(dir / "scale_20" / "B112_o0.1" / "DONE"));
}

TEST_F(Campaign, UnknownCaseIsRefused) {
    const auto r = campaign("--case scale_3/breaking");
    EXPECT_NE(r.exit_code, 0);
    EXPECT_NE(r.output.find("--case: no case scale_3/breaking in this study"), std::string::npos) << r.output;
}

// The plots, when scripts/plot_displacement.py and Debian's python3-matplotlib are there.
TEST_F(Campaign, PlotsResults) {
    const fs::path script = surge::test::source_dir() / "scripts" / "plot_displacement.py";
    if (!fs::exists(script) || std::system("/usr/bin/python3 -c 'import matplotlib' 2>/dev/null") != 0)
        GTEST_SKIP() << "no plot_displacement.py or matplotlib";
    const auto r = surge::test::run_surge("campaign " + study.string() + " -o " + dir.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_GT(fs::file_size(dir / "displacement.png"), 10000u) << r.output;
}
