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

const char* kHeader =
    "boulder,scale,xb0_over_xb,xb0 [m],displacement [m],displacement_over_S [m],mode,wall_time [s],"
    "final_speed [m/s],still_moving,run";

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
        unsetenv("FAKE_SURGE_INTERRUPT");
        unsetenv("FAKE_SURGE_INTERRUPT_STATUS");
        unsetenv("FAKE_SURGE_MOVING");
        unsetenv("FAKE_SURGE_XB_FACTOR");
    }
    void TearDown() override {
        unsetenv("FAKE_SURGE_XB_FACTOR");
        unsetenv("SURGE_EXE");
        unsetenv("FAKE_SURGE_LOG");
        unsetenv("FAKE_SURGE_FAIL");
        unsetenv("FAKE_SURGE_INTERRUPT");
        unsetenv("FAKE_SURGE_INTERRUPT_STATUS");
        unsetenv("FAKE_SURGE_MOVING");
    }
    void write_study(const std::string& positions, const std::string& run, const std::string& more_boulders = "") {
        surge::test::write_file(
            study, "<study name=\"t\">\n<basecase file=\"" + surge::test::example("flume2d_coarse.xml").string() +
                       "\"/>\n<slope toex=\"1.65\" toez=\"0\" gradient=\"0.1\"/>\n"
                       "<boulder name=\"B111\" length=\"0.01\" width=\"0.01\" height=\"0.01\" density=\"2015\" kfric=\"0.6\"/>\n"
                       "<boulder name=\"B112\" length=\"0.01\" width=\"0.01\" height=\"0.02\" density=\"2015\" kfric=\"0.6\"/>\n" +
                       more_boulders + positions + "\n<scales values=\"1 20\"/>\n" + run + "\n</study>\n");
    }
    surge::test::CommandResult campaign(const std::string& extra = "") {
        return surge::test::run_surge("campaign " + study.string() + " -o " + dir.string() + " --no-plot " + extra);
    }
    // A first campaign whose `run` stops as on SIGINT where its command line holds text
    // (fake_surge.sh), with status (130 by default) as its exit status.
    void interrupted_campaign(const std::string& text, const char* status = nullptr) {
        setenv("FAKE_SURGE_INTERRUPT", text.c_str(), 1);
        if (status) setenv("FAKE_SURGE_INTERRUPT_STATUS", status, 1);
        const auto r = campaign();
        unsetenv("FAKE_SURGE_INTERRUPT");
        unsetenv("FAKE_SURGE_INTERRUPT_STATUS");
        EXPECT_EQ(r.exit_code, 1) << r.output;
    }
    // The call line of `surge run CASE --restart --tmax T` as the campaign makes it.
    static std::string restart_call(const fs::path& casedir, const std::string& tmax) {
        return "run " + casedir.string() + " --threads " + std::to_string(surge::campaign::available_cores()) +
               " --no-vtk --restart --tmax " + tmax;
    }
    // The results.csv row of a boulder, scale and ratio (cells), empty when absent.
    std::vector<std::string> row(const std::string& b, const std::string& s, const std::string& r) {
        for (const std::string& l : lines(slurp(dir / "results.csv"))) {
            std::vector<std::string> cells;
            std::stringstream ss(l);
            std::string c;
            while (std::getline(ss, c, ',')) cells.push_back(c);
            if (cells.size() == 11 && cells[0] == b && cells[1] == s && cells[2] == r) return cells;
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
    EXPECT_EQ(row("B111", "20", "0.95"), (std::vector<std::string>{"B111", "20", "0.95", "38", "0.05", "0.0025", "sliding",
                                                                    "1.5", "0", "no", "scale_20/B111_r0.95"}));
    EXPECT_EQ(row("B112", "1", "1"), (std::vector<std::string>{"B112", "1", "1", "2", "0.05", "0.05", "sliding", "1.5", "0",
                                                                "no", "scale_1/B112_r1"}));
    // X_b and t_b per scale, and t_b / sqrt(S) = 1 / sqrt(20).
    EXPECT_EQ(slurp(dir / "breaking.csv"),
              "scale,xb [m],xb_over_S [m],tb [s],tb_over_sqrtS [s],wall_time [s]\n1,2,2,1,1,1.5\n20,40,2,1,0.2236067977,1.5\n");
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

    // A breaking point found again elsewhere (breaking.json rewritten, the breaking case
    // still done): the boulders of that scale were placed from the old X_b and run again.
    surge::test::write_file(dir / "scale_1" / "breaking" / "breaking.json", "{\"xb\": 2.1, \"tb\": 1.0}\n");
    const auto moved = campaign();
    ASSERT_EQ(moved.exit_code, 0) << moved.output;
    EXPECT_EQ(count_lines(calls), first + 3 + 8u * 3 + 4u * 3);
    EXPECT_EQ(row("B111", "1", "1")[3], "2.1");
}

TEST_F(Campaign, FailingCaseIsReportedWithItsLogWhileOthersFinish) {
    setenv("FAKE_SURGE_FAIL", "scale_1/B112_r1/", 1);
    const auto r = campaign("--jobs 2");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    const fs::path log = dir / "scale_1" / "B112_r1" / "case.log";
    EXPECT_NE(r.output.find("campaign:   scale_1/B112_r1: surge run exited with status 1 (log: " + log.string() + ")"),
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

// An interrupted run (Ctrl-C, Slurm's time limit, the machine going down) goes on from its
// checkpoint when the campaign runs again: no gencase, `run --restart` to the time it was
// going to. A blow-up starts afresh (the test above: gencase, run, post again).
TEST_F(Campaign, InterruptedCaseGoesOnFromItsCheckpoint) {
    setenv("FAKE_SURGE_INTERRUPT", "scale_1/B112_r1/", 1);
    const auto r = campaign();
    unsetenv("FAKE_SURGE_INTERRUPT");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    const fs::path c = dir / "scale_1" / "B112_r1";
    EXPECT_NE(r.output.find("scale_1/B112_r1: surge run exited with status 130"), std::string::npos) << r.output;
    EXPECT_TRUE(fs::exists(c / "FAILED"));
    EXPECT_NE(slurp(c / "RESUME").find("\"tmax\":2.0"), std::string::npos) << slurp(c / "RESUME");
    const auto dry = campaign("--dry-run");
    EXPECT_NE(dry.output.find((c / "RESUME").string() + " is there"), std::string::npos) << dry.output;
    EXPECT_NE(dry.output.find(restart_call(c / "case", "2") + " goes on"), std::string::npos) << dry.output;
    const std::size_t before = count_lines(calls);
    const auto again = campaign();
    ASSERT_EQ(again.exit_code, 0) << again.output;
    const auto calls_now = lines(slurp(calls));
    ASSERT_EQ(calls_now.size(), before + 2) << slurp(calls);
    EXPECT_EQ(calls_now[before], restart_call(c / "case", "2"));
    EXPECT_EQ(calls_now[before + 1], "post floating " + (c / "case").string() + " -o " + (c / "floating_summary.csv").string());
    EXPECT_NE(slurp(c / "case.log").find("its last run was interrupted: on from " + (c / "case" / "out" / "checkpoint.h5").string()),
              std::string::npos) << slurp(c / "case.log");
    EXPECT_TRUE(fs::exists(c / "DONE"));
    EXPECT_FALSE(fs::exists(c / "RESUME"));
    EXPECT_EQ(row("B112", "1", "1")[4], "0.05");
}

// With settle_tmax: a boulder still moving at boulder_tmax (2 s) runs on to 3 and 4 s. Its
// cases, interrupted (`interrupt`: the fake's FAKE_SURGE_INTERRUPT) and run again under
// settle_tmax `then` (s): the calls of the second campaign for scale_1/B112_r1.
class SettleCampaign : public Campaign {
protected:
    fs::path c = dir / "scale_1" / "B112_r1";
    std::vector<std::string> second_calls(const std::string& interrupt, const std::string& then) {
        write_study("<positions ratios=\"0.95 1.0\"/>", "<run breaking_tmax=\"3\" boulder_tmax=\"2\" settle_tmax=\"4\"/>");
        setenv("FAKE_SURGE_MOVING", "scale_1/B112_r1/", 1);
        interrupted_campaign(interrupt);
        noted = slurp(c / "RESUME");
        write_study("<positions ratios=\"0.95 1.0\"/>",
                    "<run breaking_tmax=\"3\" boulder_tmax=\"2\" settle_tmax=\"" + then + "\"/>");
        const std::size_t before = count_lines(calls);
        EXPECT_EQ(campaign().exit_code, 0);
        const auto all = lines(slurp(calls));
        return {all.begin() + static_cast<long>(before), all.end()};
    }
    std::string noted;  // RESUME after the first campaign
};

// Interrupted while it ran on after boulder_tmax: it goes on to the time that step was going
// to, then on as the first attempt would have.
TEST_F(SettleCampaign, InterruptedSettleRunGoesOnToItsOwnTime) {
    const auto calls_now = second_calls("--no-vtk --restart --tmax 3", "4");
    EXPECT_NE(noted.find("\"tmax\":3.0"), std::string::npos) << noted;
    ASSERT_EQ(calls_now.size(), 4u) << slurp(calls);
    EXPECT_EQ(calls_now[0], restart_call(c / "case", "3"));
    EXPECT_EQ(calls_now[2], restart_call(c / "case", "4"));
    EXPECT_EQ(row("B112", "1", "1")[9], "yes");
}

// Another settle_tmax decides how far a boulder still moving runs on: afresh.
TEST_F(SettleCampaign, InterruptedSettleRunWithAnotherSettleTmaxStartsAfresh) {
    const auto calls_now = second_calls("--no-vtk --restart --tmax 3", "2.5");
    ASSERT_EQ(calls_now.size(), 5u) << slurp(calls);  // gencase, run, post, run on to 2.5, post
    EXPECT_EQ(calls_now[0], "gencase " + (c / "case.xml").string() + " " + (c / "case").string());
    EXPECT_EQ(calls_now[3], restart_call(c / "case", "2.5"));
}

// The first run does not depend on settle_tmax: interrupted there, it goes on whatever
// settle_tmax is now, and runs on after it as the new one says.
TEST_F(SettleCampaign, InterruptedFirstRunGoesOnUnderAnotherSettleTmax) {
    const auto calls_now = second_calls("scale_1/B112_r1/case --threads", "2.5");
    ASSERT_EQ(calls_now.size(), 4u) << slurp(calls);  // on to 2, post, run on to 2.5, post
    EXPECT_EQ(calls_now[0], restart_call(c / "case", "2"));
    EXPECT_EQ(calls_now[2], restart_call(c / "case", "2.5"));
}

// A case whose inputs changed since it was interrupted starts afresh: another fingerprint
// (boulder_tmax), or the same one but another case.xml (the boulder placed from a breaking
// point found again elsewhere, breaking.json rewritten).
TEST_F(Campaign, InterruptedCaseWithOtherInputsStartsAfresh) {
    interrupted_campaign("scale_1/B112_r1/");
    write_study("<positions ratios=\"0.95 1.0\"/>", "<run breaking_tmax=\"3\" boulder_tmax=\"2.5\"/>");
    std::size_t before = count_lines(calls);
    ASSERT_EQ(campaign().exit_code, 0);
    const fs::path c = dir / "scale_1" / "B112_r1";
    EXPECT_EQ(slurp(calls).find("--restart"), std::string::npos) << slurp(calls);
    EXPECT_NE(slurp(calls).find("gencase " + (c / "case.xml").string()), std::string::npos);
    EXPECT_EQ(count_lines(calls), before + 8u * 3);  // every boulder case afresh: gencase, run, post

    fs::remove(c / "floating_summary.csv");  // not done: it runs again, and is interrupted
    interrupted_campaign("scale_1/B112_r1/");
    surge::test::write_file(dir / "scale_1" / "breaking" / "breaking.json", "{\"xb\": 2.1, \"tb\": 1.0}\n");
    before = count_lines(calls);
    ASSERT_EQ(campaign().exit_code, 0);
    EXPECT_EQ(slurp(calls).find("--restart"), std::string::npos) << slurp(calls);
    EXPECT_EQ(count_lines(calls), before + 4u * 3);  // scale 1's four boulder cases afresh, placed from 2.1 m
    EXPECT_EQ(row("B112", "1", "1")[3], "2.1");
}

// A run killed by a crash (SIGSEGV: 128 + 11) is a failure, not an interruption: afresh.
TEST_F(Campaign, CrashedRunStartsAfresh) {
    interrupted_campaign("scale_1/B112_r1/", "139");
    EXPECT_FALSE(fs::exists(dir / "scale_1" / "B112_r1" / "RESUME"));
    const std::size_t before = count_lines(calls);
    ASSERT_EQ(campaign().exit_code, 0);
    EXPECT_EQ(count_lines(calls), before + 3);  // gencase, run, post
    EXPECT_EQ(slurp(calls).find("--restart"), std::string::npos);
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

// --engine slurm --dry-run: the job scripts and the sbatch lines, with the cluster's own
// arguments from --sbatch on every line; nothing is submitted.
TEST_F(Campaign, SlurmDryRunWritesScriptsWithTheClustersArguments) {
    const auto r = campaign("--engine slurm --dry-run --jobs 4 --sbatch '--time=02:00:00 --partition=compute'");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(count_lines(calls), 0u);
    EXPECT_NE(r.output.find("would submit: sbatch --parsable --job-name=surge-t-breaking --array=0-1%4"), std::string::npos)
        << r.output;
    std::size_t lines_with = 0, at = 0;
    while ((at = r.output.find("--time=02:00:00 --partition=compute ", at)) != std::string::npos) ++lines_with, ++at;
    EXPECT_EQ(lines_with, 3u) << r.output;  // breaking, boulders_scale_1, boulders_scale_20
    EXPECT_NE(slurp(dir / "scale_20" / "B112_r1" / "job.sh").find("--case scale_20/B112_r1 -o"), std::string::npos);
    const auto bad = campaign("--engine slurm --dry-run --sbatch 'time=1'");
    EXPECT_NE(bad.exit_code, 0);
    EXPECT_NE(bad.output.find("--sbatch: 'time=1': expected sbatch options of the form --name=value"), std::string::npos)
        << bad.output;
    const auto local = campaign("--sbatch=--time=1");
    EXPECT_NE(local.exit_code, 0);
    EXPECT_NE(local.output.find("--sbatch: only with --engine slurm"), std::string::npos) << local.output;
}

// --jobs N: each case gets max(1, cores / N) threads, so threads never exceed the cores.
TEST_F(Campaign, JobsShareTheCores) {
    ASSERT_EQ(campaign("--jobs 4").exit_code, 0);
    const int expected = std::max(1, surge::campaign::available_cores() / 4);
    EXPECT_EQ(slurp(dir / "scale_1" / "B111_r1" / "case" / "run_args").rfind("--threads " + std::to_string(expected) + " ", 0), 0u);
}

// A case alone, nothing running beside it and nothing else ready (the convergence
// campaign's breaking case, which its boulder cases wait for), gets every core; cases that
// run side by side share them.
TEST_F(Campaign, ACaseAloneGetsEveryCore) {
    write_study("<positions ratios=\"0.95 1.0\"/>", "<run breaking_tmax=\"3\" boulder_tmax=\"2\"/>",
                "<convergence basecase=\"" + surge::test::example("flume2d.xml").string() +
                    "\" boulders=\"B112\" positions=\"0.95 1.0\" scales=\"1\"/>\n");
    const auto r = campaign("--jobs 2");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const int cores = surge::campaign::available_cores(), shared = std::max(1, cores / 2);
    auto threads_of = [&](const fs::path& c) { return slurp(c / "case" / "run_args").substr(0, slurp(c / "case" / "run_args").find(" --no-vtk")); };
    EXPECT_EQ(threads_of(dir / "scale_1" / "breaking"), "--threads " + std::to_string(shared));
    EXPECT_EQ(threads_of(dir / "scale_20" / "breaking"), "--threads " + std::to_string(shared));
    EXPECT_EQ(threads_of(dir / "convergence" / "scale_1" / "breaking"), "--threads " + std::to_string(cores));
    EXPECT_EQ(threads_of(dir / "convergence" / "scale_1" / "B112_r0.95"), "--threads " + std::to_string(shared));
    EXPECT_EQ(threads_of(dir / "convergence" / "scale_1" / "B112_r1"), "--threads " + std::to_string(shared));
    EXPECT_NE(r.output.find(std::to_string(shared) + " thread(s) each, " + std::to_string(cores) + " for a case alone"),
              std::string::npos) << r.output;
}

TEST_F(Campaign, OffsetsAreScaled) {
    write_study("<positions offsets=\"0.1\"/>", "");
    ASSERT_EQ(campaign().exit_code, 0);
    // X_B0 = X_b + 0.1 S = 40 + 2 m at scale 20: X_B0 / X_b = 1.05. No tmax: the case's own.
    EXPECT_EQ(row("B111", "20", "1.05"), (std::vector<std::string>{"B111", "20", "1.05", "42", "0.05", "0.0025", "sliding",
                                                                    "1.5", "0", "no", "scale_20/B111_o0.1"}));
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
    // The results page (scripts/study_report.py), with its figure, from the same results.
    const std::string page = slurp(dir / "study.md");
    EXPECT_NE(page.find("- 8 of 8 boulder cases done"), std::string::npos) << page << r.output;
    EXPECT_NE(page.find("| 20 | 40.0000 | 2.0000 | 1.000 | 0.224 |"), std::string::npos) << page;
    EXPECT_NE(page.find("| B111 | 0.95 | 50.0, sliding | 2.5, sliding |"), std::string::npos) << page;
    // dx is the same 0.05 m at both scales, so displacement / S is 20 times smaller at 20.
    EXPECT_NE(page.find("0 of 4 pairs that slide at both scales within 25 %"), std::string::npos) << page;
    EXPECT_NE(page.find("X_b / S within 2 % of scale 1: **holds**"), std::string::npos) << page;
    EXPECT_GT(fs::file_size(dir / "study" / "displacement.png"), 10000u);
}

// <convergence>: its cases run after the study's, into DIR/convergence, each as the hidden
// command with --part convergence; a rerun skips them too.
TEST_F(Campaign, ConvergenceSubsetRunsIntoItsOwnFolder) {
    write_study("<positions ratios=\"0.95 1.0\"/>", "<run breaking_tmax=\"3\" boulder_tmax=\"2\"/>",
                "<convergence basecase=\"" + surge::test::example("flume2d.xml").string() +
                    "\" boulders=\"B112\" positions=\"1.0\" scales=\"1\"/>\n");
    const auto r = campaign();
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(count_lines(calls), 2u * 3 + 1 + 8u * 3 + 2u * 3);
    const fs::path sub = dir / "convergence";
    EXPECT_TRUE(fs::exists(sub / "scale_1" / "breaking" / "DONE"));
    EXPECT_TRUE(fs::exists(sub / "scale_1" / "B112_r1" / "DONE"));
    EXPECT_FALSE(fs::exists(sub / "scale_20"));
    // Its gencase got the finer base case: flume2d.xml's own dp (no <dp> in either).
    EXPECT_NE(slurp(sub / "scale_1" / "breaking" / "case.xml").find("dp=\"0.00125\""), std::string::npos);
    EXPECT_EQ(lines(slurp(sub / "results.csv")).size(), 2u);
    EXPECT_EQ(lines(slurp(dir / "results.csv")).size(), 9u);
    EXPECT_NE(slurp(sub / "scale_1" / "B112_r1" / "case.log").find("of study t_convergence"), std::string::npos);
    const auto again = campaign();
    ASSERT_EQ(again.exit_code, 0) << again.output;
    EXPECT_EQ(count_lines(calls), 2u * 3 + 1 + 8u * 3 + 2u * 3);
    EXPECT_NE(again.output.find("study t_convergence: 2 cases (2 already done)"), std::string::npos) << again.output;
}

// place="similar": the scale-20 boulders at 20 times their scale-1 position, whatever the
// scale-20 breaking case says (here 1 % further: 40.4 m); X_B0/X_b reports where they are.
TEST_F(Campaign, SimilarPlacementUsesTwentyTimesTheScaleOnePosition) {
    setenv("FAKE_SURGE_XB_FACTOR", "1.01", 1);
    ASSERT_EQ(campaign().exit_code, 0);
    EXPECT_EQ(row("B111", "20", "0.95")[3], "38.38");  // own X_b: 0.95 x 40.4 m
    write_study("<positions ratios=\"0.95 1.0\" place=\"similar\"/>", "<run breaking_tmax=\"3\" boulder_tmax=\"2\"/>");
    const std::size_t before = count_lines(calls);
    const auto r = campaign("--engine local --jobs 2");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // Scale 1's cases are placed as before and stay done; scale 20's 4 run again.
    EXPECT_EQ(count_lines(calls), before + 4u * 3);
    EXPECT_EQ(row("B111", "20", "0.9405940594"), (std::vector<std::string>{"B111", "20", "0.9405940594", "38", "0.05", "0.0025",
                                                                            "sliding", "1.5", "0", "no", "scale_20/B111_r0.95"}));
    EXPECT_EQ(row("B111", "1", "0.95")[3], "1.9");
    EXPECT_NE(slurp(dir / "scale_20" / "B111_r0.95" / "case.log").find("placed at 20 times its scale-1 position"),
              std::string::npos);
    // Slurm: the scale-20 boulder array waits for both breaking tasks.
    fs::remove_all(dir);
    const auto dry = campaign("--engine slurm --dry-run");
    ASSERT_EQ(dry.exit_code, 0) << dry.output;
    EXPECT_NE(dry.output.find("--dependency=afterok:BREAKING_JOB_1:BREAKING_JOB_0 --kill-on-invalid-dep=yes"), std::string::npos)
        << dry.output;
    EXPECT_NE(dry.output.find("--dependency=afterok:BREAKING_JOB_0 --kill-on-invalid-dep=yes"), std::string::npos) << dry.output;
}

// A boulder still moving at the end of its run is flagged in results.csv.
TEST_F(Campaign, BoulderStillMovingIsFlagged) {
    setenv("FAKE_SURGE_MOVING", "scale_1/B112_r1/", 1);
    ASSERT_EQ(campaign().exit_code, 0);
    EXPECT_EQ(row("B112", "1", "1")[8], "0.004");
    EXPECT_EQ(row("B112", "1", "1")[9], "yes");
    EXPECT_EQ(row("B112", "1", "0.95")[9], "no");
}

// <run settle_tmax>: a boulder still moving at boulder_tmax runs on from its checkpoint,
// sqrt(S) s at a time, until settle_tmax sqrt(S); one that stopped does not.
TEST_F(Campaign, BoulderStillMovingRunsOnUntilSettleTmax) {
    write_study("<positions ratios=\"0.95 1.0\"/>", "<run breaking_tmax=\"3\" boulder_tmax=\"2\" settle_tmax=\"4\"/>");
    setenv("FAKE_SURGE_MOVING", "B112_r1/", 1);
    ASSERT_EQ(campaign().exit_code, 0);
    const std::string log = slurp(calls);
    const std::string s1 = (dir / "scale_1" / "B112_r1" / "case").string();
    EXPECT_NE(log.find("run " + s1 + " --threads "), std::string::npos);
    for (const char* t : {"3", "4"})
        EXPECT_NE(log.find(s1 + " --threads " + std::to_string(surge::campaign::available_cores()) +
                           " --no-vtk --restart --tmax " + t + "\n"),
                  std::string::npos)
            << t << "\n" << log;
    EXPECT_EQ(log.find(s1 + " --threads " + std::to_string(surge::campaign::available_cores()) + " --no-vtk --restart --tmax 5"),
              std::string::npos);
    // Scale 20: from 2 sqrt(20) = 8.94427191 s by sqrt(20) = 4.472135955 s, to 4 sqrt(20) = 17.88854382 s.
    EXPECT_NE(log.find("--restart --tmax 13.41640786\n"), std::string::npos) << log;
    EXPECT_NE(log.find("--restart --tmax 17.88854382\n"), std::string::npos) << log;
    EXPECT_EQ(row("B112", "1", "1")[9], "yes");  // still moving at settle_tmax: flagged
    std::size_t restarts = 0;
    for (std::size_t at = 0; (at = log.find("--restart", at)) != std::string::npos; ++at) ++restarts;
    EXPECT_EQ(restarts, 4u);  // two per scale, for B112_r1 only
    // Done whatever settle_tmax is when the boulder stopped; run again to a later one when not.
    const std::size_t before = count_lines(calls);
    write_study("<positions ratios=\"0.95 1.0\"/>", "<run breaking_tmax=\"3\" boulder_tmax=\"2\" settle_tmax=\"5\"/>");
    ASSERT_EQ(campaign().exit_code, 0);
    EXPECT_EQ(count_lines(calls), before + 2u * (3 + 3 * 2));  // B112_r1 at both scales: 3 steps, 3 restarts
}

// In 2-D a boulder that differs from another only in W is the same case: its cases run no
// tool and copy the other's rows, under their own name, with the run they come from.
TEST_F(Campaign, WidthTwinCopiesTheRunsOfItsOriginal) {
    write_study("<positions ratios=\"0.95 1.0\"/>", "<run breaking_tmax=\"3\" boulder_tmax=\"2\"/>",
                "<boulder name=\"B121\" length=\"0.01\" width=\"0.02\" height=\"0.01\" density=\"2015\" kfric=\"0.6\"/>\n");
    const auto r = campaign("--jobs 2");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(slurp(calls).find("B121"), std::string::npos) << "no tool may run for the twin";
    EXPECT_EQ(count_lines(calls), 2u * 3 + 1 + 8u * 3);
    EXPECT_NE(r.output.find("B121 differs from B111 only in width W"), std::string::npos) << r.output;
    EXPECT_EQ(row("B121", "20", "1"), (std::vector<std::string>{"B121", "20", "1", "40", "0.05", "0.0025", "sliding", "1.5",
                                                                 "0", "no", "scale_20/B111_r1"}));
    EXPECT_EQ(lines(slurp(dir / "results.csv")).size(), 13u);
    EXPECT_TRUE(fs::exists(dir / "scale_1" / "B121_r0.95" / "DONE"));
    // The rerun skips the twins too.
    const auto again = campaign();
    ASSERT_EQ(again.exit_code, 0) << again.output;
    EXPECT_NE(again.output.find("14 cases (14 already done)"), std::string::npos) << again.output;
    EXPECT_EQ(count_lines(calls), 2u * 3 + 1 + 8u * 3);
    // Its original failed: the twin fails without running, naming it.
    fs::remove_all(dir);
    setenv("FAKE_SURGE_FAIL", "scale_1/B111_r1/", 1);
    const auto failed = campaign();
    EXPECT_EQ(failed.exit_code, 1);
    EXPECT_NE(failed.output.find("scale_1/B121_r1: not run: its width twin scale_1/B111_r1 failed"), std::string::npos)
        << failed.output;
    EXPECT_FALSE(row("B121", "1", "0.95").empty());
}

// The breaking case runs again (its output lost) and finds another X_b: the boulder cases
// of that scale that were done are placed again, and only those.
TEST_F(Campaign, BoulderCasesFollowABreakingCaseThatRanAgain) {
    ASSERT_EQ(campaign().exit_code, 0);
    const std::size_t first = count_lines(calls);
    // A breaking.json lost: the breaking case runs again; the fake finds X_b = 2 m again, so
    // no boulder case runs.
    fs::remove(dir / "scale_1" / "breaking" / "breaking.json");
    auto r = campaign();
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(count_lines(calls), first + 3);
    // Its run lost while breaking.json says 2.1 m: it runs again and writes 2 m, so the
    // scale-1 boulder cases (placed from 2.1 m) run again in the same campaign.
    surge::test::write_file(dir / "scale_1" / "breaking" / "breaking.json", "{\"xb\": 2.1, \"tb\": 1.0}\n");
    ASSERT_EQ(campaign().exit_code, 0);  // places them from 2.1 m
    EXPECT_EQ(row("B111", "1", "1")[3], "2.1");
    const std::size_t before = count_lines(calls);
    fs::remove(dir / "scale_1" / "breaking" / "case" / "out" / "run_summary.json");
    r = campaign();
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(count_lines(calls), before + 3 + 4u * 3) << r.output;
    EXPECT_EQ(row("B111", "1", "1")[3], "2");
    EXPECT_NE(r.output.find("scale_1/B111_r1 runs again: its boulder was placed at X_B0 = 2.1 m"), std::string::npos) << r.output;
}
