// The run loop on its own (with the FakeSimulation test double): output cadence and
// layout, the .pvd series, checkpoint and restart bit-identity, stop requests, blow-ups,
// the out/ folder policy and errors for missing, foreign and corrupt case folders.
#include "test_run_fake.hpp"
#include "test_support.hpp"

#include "surge/core/errors.hpp"
#include "surge/solver/run/part_output.hpp"
#include "surge/solver/run/run_loop.hpp"
#include "surge/solver/run/signals.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tinyxml2.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

using namespace surge;
using namespace surge::solver;
using surge::test::FakeScript;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

struct FakeRun {
    test::TempDir dir;
    std::ostringstream console;
    fs::path casedir() const { return dir.path() / "case"; }
    fs::path out() const { return casedir() / "out"; }

    explicit FakeRun(const CaseModel& m = test::fake_case()) {
        fs::create_directories(casedir());
        write_case_file((casedir() / kCaseFileName).string(), m);
    }
    RunOutcome run(FakeScript script = {}, bool restart = false, std::optional<double> tmax = {},
                   std::uint64_t stop_after = 0, int threads = 1) {
        RunOptions o;
        o.casedir = casedir();
        o.threads = threads;
        o.tmax = tmax;
        o.restart = restart;
        o.console = &console;
        o.stop_after_steps = stop_after;
        o.make_simulation = [script](const CaseModel& m) {
            return std::make_unique<test::FakeSimulation>(m, script);
        };
        return run_case(o);
    }
};

std::vector<fs::path> part_files(const fs::path& out) {
    std::vector<fs::path> v;
    for (const auto& e : fs::directory_iterator(out)) {
        const std::string n = e.path().filename().string();
        if (n.rfind("part_", 0) == 0) v.push_back(e.path());
    }
    std::sort(v.begin(), v.end());
    return v;
}

// Same part files, byte for byte (names and contents).
void expect_same_parts(const fs::path& a, const fs::path& b) {
    const auto pa = part_files(a), pb = part_files(b);
    ASSERT_EQ(pa.size(), pb.size());
    for (std::size_t k = 0; k < pa.size(); ++k) {
        EXPECT_EQ(pa[k].filename(), pb[k].filename());
        EXPECT_TRUE(slurp(pa[k]) == slurp(pb[k])) << pa[k].filename() << " differs";
    }
}

FakeScript exclusions() {
    FakeScript s;
    s.exclude[20] = 9;
    s.exclude[61] = 14;
    return s;
}

}  // namespace

TEST(RunLoop, WritesPartFilesAtEachTimeOut) {
    FakeRun r;
    const RunOutcome o = r.run();
    ASSERT_EQ(o.status, RunStatus::Finished) << o.message;
    EXPECT_EQ(o.exit_code, 0);
    // TimeMax 0.1, TimeOut 0.02: part_0000 (t = 0) to part_0005.
    for (int k = 0; k <= 5; ++k) {
        const fs::path p = r.out() / (part_stem(k) + ".h5");
        ASSERT_TRUE(fs::exists(p)) << p;
        h5::File f = h5::File::open_read(p.string());
        EXPECT_EQ(f.attr_string("/", "format"), "surge-part");
        const double t = f.attr_double("/", "time");
        // Output at the first step reaching k*TimeOut: within one dt (<= 1.25e-3) after it.
        EXPECT_GE(t, k * 0.02 - 1e-12);
        EXPECT_LT(t, k * 0.02 + 1.25e-3 + 1e-12);
        const std::size_t n = 36;
        EXPECT_EQ(f.read<std::uint32_t>("/particles/id").size(), n);
        EXPECT_EQ(f.read<double>("/particles/pos", 3).size(), 3 * n);
        EXPECT_EQ(f.read<float>("/particles/vel", 3).size(), 3 * n);
        EXPECT_EQ(f.read<float>("/particles/rho").size(), n);
        EXPECT_EQ(f.read<float>("/particles/press").size(), n);
        EXPECT_EQ(f.read<std::uint8_t>("/particles/type").size(), n);
        EXPECT_EQ(f.read<std::uint16_t>("/particles/mk").size(), n);
    }
    EXPECT_FALSE(fs::exists(r.out() / "part_0006.h5"));
    // The fake's dt averages 1e-3: 100 +- a few steps to reach 0.1 s.
    EXPECT_NEAR(static_cast<double>(o.summary.steps), 100.0, 5.0);
    EXPECT_GE(o.summary.simulated_seconds, 0.1 - 1e-12);
}

TEST(RunLoop, VtuAndPvdMatchTheParts) {
    FakeRun r;
    ASSERT_EQ(r.run().status, RunStatus::Finished);
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile((r.out() / "parts.pvd").c_str()), tinyxml2::XML_SUCCESS);
    auto* coll = doc.FirstChildElement("VTKFile")->FirstChildElement("Collection");
    int k = 0;
    for (auto* ds = coll->FirstChildElement("DataSet"); ds; ds = ds->NextSiblingElement(), ++k) {
        EXPECT_EQ(std::string(ds->Attribute("file")), part_stem(k) + ".vtu");
        h5::File f = h5::File::open_read((r.out() / (part_stem(k) + ".h5")).string());
        // The pvd prints 9 significant digits.
        EXPECT_NEAR(ds->DoubleAttribute("timestep"), f.attr_double("/", "time"), 1e-8);
        vtkNew<vtkXMLUnstructuredGridReader> rd;
        rd->SetFileName((r.out() / (part_stem(k) + ".vtu")).c_str());
        rd->Update();
        vtkUnstructuredGrid* g = rd->GetOutput();
        ASSERT_EQ(g->GetNumberOfPoints(), 36);
        for (const char* name : {"Vel", "Rhop", "Press", "Idp", "Type", "Mk"})
            EXPECT_NE(g->GetPointData()->GetArray(name), nullptr) << name;
        const auto pos = f.read<double>("/particles/pos", 3);
        double x[3];
        g->GetPoint(35, x);
        EXPECT_EQ(x[0], pos[3 * 35]);
        EXPECT_EQ(x[2], pos[3 * 35 + 2]);
    }
    EXPECT_EQ(k, 6);
}

TEST(RunLoop, SummaryLogAndExcludedCsv) {
    FakeRun r;
    const RunOutcome o = r.run(exclusions());
    ASSERT_EQ(o.status, RunStatus::Finished);
    const auto j = nlohmann::json::parse(slurp(r.out() / "run_summary.json"));
    EXPECT_EQ(j["status"], "finished");
    EXPECT_EQ(j["particles"], 36);
    EXPECT_EQ(j["particles_final"], 34);
    EXPECT_EQ(j["excluded"], 2);
    EXPECT_EQ(j["steps"].get<std::uint64_t>(), o.summary.steps);
    EXPECT_EQ(j["threads"], 1);
    EXPECT_GT(j["peak_memory_bytes"].get<double>(), 1e6);  // any process holds > 1 MB
    EXPECT_GT(j["particle_steps_per_second"].get<double>(), 0);
    // The fake counts 10 pairs per particle still present per step, and particle-steps
    // use the particle count at the start (36): the ratio lies in [10 * 34/36, 10].
    const double ratio = j["pair_interactions_per_second"].get<double>() /
                         j["particle_steps_per_second"].get<double>();
    EXPECT_GE(ratio, 10.0 * 34 / 36 - 1e-9);
    EXPECT_LE(ratio, 10.0 + 1e-9);
    std::istringstream csv(slurp(r.out() / "excluded.csv"));
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(line, "time [s],id,x [m],y [m],z [m],vx [m/s],vy [m/s],vz [m/s],rho [kg/m^3],reason");
    std::getline(csv, line);
    EXPECT_NE(line.find(",9,"), std::string::npos) << line;
    std::getline(csv, line);
    EXPECT_NE(line.find(",14,"), std::string::npos) << line;
    EXPECT_FALSE(std::getline(csv, line));
    const std::string log = slurp(r.out() / "run.log");
    EXPECT_NE(log.find("TimeOut 0.02"), std::string::npos);
    EXPECT_NE(log.find("finished at t ="), std::string::npos);
    EXPECT_NE(log.find("particle-steps/s"), std::string::npos);
}

TEST(RunLoop, StopRequestThenRestartIsBitIdentical) {
    FakeRun full, split;
    const RunOutcome whole = full.run(exclusions());
    ASSERT_EQ(whole.status, RunStatus::Finished);
    // Stop mid-interval (step 37 lies between the outputs near steps 20 and 40) and
    // before the second exclusion, so excluded.csv must be cut back and continued.
    const RunOutcome a = split.run(exclusions(), false, {}, 37);
    ASSERT_EQ(a.status, RunStatus::Interrupted) << a.message;
    EXPECT_EQ(a.exit_code, 128 + SIGINT);
    EXPECT_NE(a.message.find("--restart"), std::string::npos);
    EXPECT_EQ(a.summary.steps, 37u);
    const RunOutcome b = split.run(exclusions(), true);
    ASSERT_EQ(b.status, RunStatus::Finished) << b.message;
    EXPECT_EQ(b.summary.steps, whole.summary.steps);
    EXPECT_EQ(b.summary.steps_this_run, whole.summary.steps - 37);
    expect_same_parts(full.out(), split.out());
    EXPECT_EQ(slurp(full.out() / "excluded.csv"), slurp(split.out() / "excluded.csv"));
    EXPECT_EQ(slurp(full.out() / "parts.pvd"), slurp(split.out() / "parts.pvd"));
}

TEST(RunLoop, ExtendingTmaxByRestartIsBitIdentical) {
    FakeRun full, split;
    ASSERT_EQ(full.run(exclusions()).status, RunStatus::Finished);
    ASSERT_EQ(split.run(exclusions(), false, 0.05).status, RunStatus::Finished);
    EXPECT_TRUE(fs::exists(split.out() / "part_0002.h5"));
    EXPECT_FALSE(fs::exists(split.out() / "part_0003.h5"));
    const RunOutcome b = split.run(exclusions(), true, 0.1);
    ASSERT_EQ(b.status, RunStatus::Finished) << b.message;
    EXPECT_TRUE(b.summary.restarted);
    expect_same_parts(full.out(), split.out());
    EXPECT_EQ(slurp(full.out() / "excluded.csv"), slurp(split.out() / "excluded.csv"));
}

TEST(RunLoop, ThreadCountDoesNotChangeParts) {
    FakeRun one, two;
    ASSERT_EQ(one.run({}, false, {}, 0, 1).status, RunStatus::Finished);
    const RunOutcome o = two.run({}, false, {}, 0, 2);
    ASSERT_EQ(o.status, RunStatus::Finished);
    EXPECT_EQ(o.summary.threads, 2);
    expect_same_parts(one.out(), two.out());
}

TEST(RunLoop, RestartWithoutCheckpointIsAnError) {
    FakeRun r;
    try {
        r.run({}, true);
        FAIL() << "expected RunError";
    } catch (const RunError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("checkpoint.h5: no checkpoint to restart from"), std::string::npos) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos);
    }
}

TEST(RunLoop, FreshRunMovesOldOutputAside) {
    FakeRun r;
    ASSERT_EQ(r.run({}, false, 0.02).status, RunStatus::Finished);
    const std::string old_part = slurp(r.out() / "part_0001.h5");
    ASSERT_EQ(r.run({}, false, 0.04).status, RunStatus::Finished);
    const fs::path aside = r.casedir() / "out.old-1";
    ASSERT_TRUE(fs::exists(aside / "part_0001.h5"));
    EXPECT_EQ(slurp(aside / "part_0001.h5"), old_part);
    EXPECT_FALSE(fs::exists(aside / "part_0002.h5"));
    EXPECT_TRUE(fs::exists(r.out() / "part_0002.h5"));
    EXPECT_NE(slurp(r.out() / "run.log").find("out.old-1"), std::string::npos);
    ASSERT_EQ(r.run({}, false, 0.02).status, RunStatus::Finished);
    EXPECT_TRUE(fs::exists(r.casedir() / "out.old-2" / "part_0002.h5"));
}

TEST(RunLoop, BlowUpNamesStepParticleAndLastGoodPart) {
    FakeRun r;
    FakeScript s;
    s.blow_up_at_step = 50;   // t ~ 0.05: the last part before it is part_0002 (t ~ 0.04)
    s.blow_up_particle = 23;
    const RunOutcome o = r.run(s);
    ASSERT_EQ(o.status, RunStatus::Failed);
    EXPECT_EQ(o.exit_code, 1);
    EXPECT_NE(o.message.find("step 50"), std::string::npos) << o.message;
    EXPECT_NE(o.message.find("particle id 23"), std::string::npos) << o.message;
    EXPECT_NE(o.message.find("part_0002.h5"), std::string::npos) << o.message;
    EXPECT_NE(slurp(r.out() / "run.log").find(o.message), std::string::npos);
    EXPECT_EQ(nlohmann::json::parse(slurp(r.out() / "run_summary.json"))["status"], "failed");
    // What was written stays whole: part_0002 and the checkpoint from it read back.
    h5::File f = h5::File::open_read((r.out() / "part_0002.h5").string());
    EXPECT_EQ(f.read<std::uint32_t>("/particles/id").size(), 36u);
    EXPECT_FALSE(fs::exists(r.out() / "part_0003.h5"));
    // ... and a restart goes on from the last checkpoint (an output, before the blow-up).
    h5::File c = h5::File::open_read((r.out() / "checkpoint.h5").string());
    EXPECT_EQ(c.attr_int("/runloop", "next_out_index"), 3);
}

TEST(RunLoop, AllFluidExcludedStopsTheRun) {
    CaseModel m = test::fake_case(1, 2);   // two fluid particles, ids 1 and 2
    FakeRun r(m);
    FakeScript s;
    s.exclude[5] = 1;
    s.exclude[7] = 2;
    const RunOutcome o = r.run(s);
    ASSERT_EQ(o.status, RunStatus::Failed);
    EXPECT_NE(o.message.find("all fluid particles excluded"), std::string::npos) << o.message;
    EXPECT_NE(o.message.find("step 7"), std::string::npos) << o.message;
    EXPECT_NE(o.message.find("particle id 2"), std::string::npos) << o.message;
    EXPECT_NE(o.message.find("part_0000.h5"), std::string::npos) << o.message;
}

TEST(RunLoop, MissingForeignOrCorruptCaseFolderIsOneLineError) {
    test::TempDir d;
    auto message = [&](const fs::path& casedir) {
        RunOptions o;
        o.casedir = casedir;
        try {
            run_case(o);
        } catch (const RunError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    std::string m = message(d / "nowhere");
    EXPECT_NE(m.find("no such case folder"), std::string::npos) << m;
    fs::create_directories(d / "empty");
    m = message(d / "empty");
    EXPECT_NE(m.find("not a case folder (no case.h5"), std::string::npos) << m;
    // Foreign: a valid HDF5 file that is not a Surge case.
    fs::create_directories(d / "foreign");
    {
        h5::File f = h5::File::create((d / "foreign" / "case.h5").string());
        f.create_group("/x");
        f.save();
    }
    m = message(d / "foreign");
    EXPECT_NE(m.find("not a Surge case file"), std::string::npos) << m;
    // Corrupt: garbage bytes; and a real case file cut in half.
    test::write_file(d / "garbage" / "case.h5", "this is not HDF5 at all\n");
    m = message(d / "garbage");
    EXPECT_NE(m.find("case.h5"), std::string::npos) << m;
    EXPECT_NE(m.find("not an HDF5 file"), std::string::npos) << m;
    fs::create_directories(d / "cut");
    write_case_file((d / "cut" / "case.h5").string(), test::fake_case(30, 30));
    fs::resize_file(d / "cut" / "case.h5", fs::file_size(d / "cut" / "case.h5") / 2);
    m = message(d / "cut");
    EXPECT_NE(m.find("case.h5"), std::string::npos) << m;
    for (const auto& sub : {"nowhere", "empty", "foreign", "garbage", "cut"})
        EXPECT_FALSE(fs::exists(d / sub / "out")) << sub << ": no output for a bad case";
}

TEST(RunLoop, SignalHandlerOnlyRaisesTheFlagAndIsRestored) {
    struct sigaction before {};
    sigaction(SIGTERM, nullptr, &before);
    {
        StopSignals s;
        EXPECT_FALSE(s.requested());
        raise(SIGTERM);   // would kill the test process without the handler
        EXPECT_TRUE(s.requested());
        EXPECT_EQ(s.signal_number(), SIGTERM);
        EXPECT_STREQ(signal_name(s.signal_number()), "SIGTERM");
    }
    struct sigaction after {};
    sigaction(SIGTERM, nullptr, &after);
    EXPECT_EQ(after.sa_handler, before.sa_handler);
}

TEST(RunLoop, RestartAfterADeathBetweenCheckpointsCutsExcludedCsvBack) {
    // A run that dies after its last checkpoint (here a blow-up at step 70; kill -9 is the
    // same) has appended excluded.csv rows (step 61) the checkpoint (output near step 60)
    // does not cover. A restart must cut them off and remake them: same files as a run
    // that never died.
    FakeRun full, died;
    ASSERT_EQ(full.run(exclusions()).status, RunStatus::Finished);
    FakeScript s = exclusions();
    s.blow_up_at_step = 70;
    s.blow_up_particle = 3;
    ASSERT_EQ(died.run(s).status, RunStatus::Failed);
    const std::string csv = slurp(died.out() / "excluded.csv");
    ASSERT_NE(csv.find(",14,"), std::string::npos) << "the step-61 row was written";
    h5::File c = h5::File::open_read((died.out() / "checkpoint.h5").string());
    ASSERT_LT(c.attr_int("/", "step"), 61);
    ASSERT_EQ(died.run(exclusions(), true).status, RunStatus::Finished);
    expect_same_parts(full.out(), died.out());
    EXPECT_EQ(slurp(full.out() / "excluded.csv"), slurp(died.out() / "excluded.csv"));
}

TEST(RunLoop, RestartRemakesPartFilesWrittenAfterTheCheckpoint) {
    // A run killed between writing a part file and replacing the checkpoint leaves a part
    // the checkpoint does not know; the restart must replace it, and say so.
    FakeRun full, killed;
    ASSERT_EQ(full.run().status, RunStatus::Finished);
    ASSERT_EQ(killed.run({}, false, 0.05).status, RunStatus::Finished);
    test::write_file(killed.out() / "part_0003.h5", "left over by a killed run");
    test::write_file(killed.out() / "part_0004.vtu", "left over by a killed run");
    ASSERT_EQ(killed.run({}, true, 0.1).status, RunStatus::Finished);
    expect_same_parts(full.out(), killed.out());
    const std::string log = slurp(killed.out() / "run.log");
    EXPECT_NE(log.find("removed part_0003"), std::string::npos) << log;
}

namespace {
// `surge run --restart` on the fake run's case folder, with a fresh fake simulation.
RunOptions restart_options(FakeRun& r) {
    RunOptions o;
    o.casedir = r.casedir();
    o.restart = true;
    o.console = &r.console;
    o.make_simulation = [](const CaseModel& m) {
        return std::make_unique<test::FakeSimulation>(m, FakeScript{});
    };
    return o;
}
}  // namespace

TEST(RunLoop, RestartRefusesAForeignCheckpointOrANewTout) {
    FakeRun r;
    ASSERT_EQ(r.run({}, false, 0.05).status, RunStatus::Finished);
    RunOptions o = restart_options(r);
    o.tout = 0.03;
    try {
        run_case(o);
        ADD_FAILURE() << "expected RunError for a new --tout";
    } catch (const RunError& e) {
        EXPECT_NE(std::string(e.what()).find("--tout 0.03 differs"), std::string::npos) << e.what();
    }
    o.tout.reset();
    CaseModel other = test::fake_case();
    other.parameters.visco = 0.5;   // the case was regenerated with other settings
    write_case_file((r.casedir() / kCaseFileName).string(), other);
    try {
        run_case(o);
        ADD_FAILURE() << "expected RunError for a checkpoint of another case";
    } catch (const RunError& e) {
        EXPECT_NE(std::string(e.what()).find("written for a different case.h5"), std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(fs::exists(r.out() / "part_0002.h5")) << "a refused restart changes nothing";
}

// A checkpoint written before a configuration field existed (here: the shifting zones and
// the floating bodies' time lists, added 2026-12-18) holds that field's default: the
// restart takes it as the same case. Another setting still differs and is refused.
TEST(RunLoop, RestartAcceptsACheckpointWrittenWithoutTheNewerFields) {
    FakeRun r;
    ASSERT_EQ(r.run({}, false, 0.05).status, RunStatus::Finished);
    const fs::path ckpt = r.out() / "checkpoint.h5";
    {
        auto f = h5::File::open_update(ckpt.string());
        nlohmann::json cfg = nlohmann::json::parse(f.attr_string("/runloop", "case_config"));
        ASSERT_TRUE(cfg.at("parameters").contains("shifting_zones"));
        cfg["parameters"].erase("shifting_zones");   // as an older Surge wrote it
        f.set_attr("/runloop", "case_config", cfg.dump());
        f.save();
    }
    RunOptions o = restart_options(r);
    o.tmax = 0.08;
    EXPECT_EQ(run_case(o).status, RunStatus::Finished);
}

// Issue 17, item 3. floating.csv prints times with 10 digits and the gauge files with 9:
// about half the checkpoint times print rounded up, and a restart that cut the files back
// by printed time dropped the row written at the checkpoint itself (11 rows instead of
// 12). Restarts from output checkpoints (a run extended with --tmax) and from stops at
// arbitrary steps (a gauge sampling every step has a row there) must both give the files
// of an uninterrupted run, byte for byte.
TEST(RunLoop, RestartKeepsTheRowsAtTheCheckpointInFloatingAndGaugeFiles) {
    CaseModel m = test::fake_case();
    m.domain.min = Vec3(-1, 0, -1);   // gauges must lie inside a domain
    m.domain.max = Vec3(1, 0, 1);
    Gauge every_step;
    every_step.kind = "velocity";
    every_step.name = "probe";
    every_step.point0 = every_step.point2 = Vec3(0.12, 0, 0.02);
    every_step.computedt = 1e-6;   // due at every step (dt ~ 1e-3)
    m.gauges.push_back(every_step);
    FakeScript script;
    script.floating = true;
    FakeRun full(m);
    ASSERT_EQ(full.run(script).status, RunStatus::Finished);
    const std::string floating = slurp(full.out() / "floating.csv"), gauge = slurp(full.out() / "gauges" / "probe.csv");
    ASSERT_EQ(std::count(floating.begin(), floating.end(), '\n'), 1 + 6) << "header + 6 outputs";
    for (double tmax : {0.02, 0.04, 0.06, 0.08}) {   // each ends on an output (and its row)
        FakeRun split(m);
        ASSERT_EQ(split.run(script, false, tmax).status, RunStatus::Finished);
        ASSERT_EQ(split.run(script, true).status, RunStatus::Finished);
        EXPECT_EQ(slurp(split.out() / "floating.csv"), floating) << "extended from tmax " << tmax;
        EXPECT_EQ(slurp(split.out() / "gauges" / "probe.csv"), gauge) << "extended from tmax " << tmax;
    }
    for (std::uint64_t stop : {23u, 37u, 41u, 58u}) {   // the gauge has a row at the stop
        FakeRun split(m);
        ASSERT_EQ(split.run(script, false, {}, stop).status, RunStatus::Interrupted);
        ASSERT_EQ(split.run(script, true).status, RunStatus::Finished);
        EXPECT_EQ(slurp(split.out() / "gauges" / "probe.csv"), gauge) << "stopped at step " << stop;
        EXPECT_EQ(slurp(split.out() / "floating.csv"), floating) << "stopped at step " << stop;
    }
}

// Issue 17, item 5: what the solver would take on trust is checked before the first step
// and nothing is written (no part_0000 with a NaN in it).
TEST(RunLoop, NonFiniteOrOutOfDomainParticlesAreRefusedBeforeTheFirstStep) {
    auto refusal = [](CaseModel m) {
        FakeRun r(m);
        try {
            r.run();
        } catch (const RunError& e) {
            EXPECT_FALSE(fs::exists(r.out() / "part_0000.h5")) << e.what();
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CaseModel m = test::fake_case();
    m.domain.min = Vec3(-1, 0, -1);
    m.domain.max = Vec3(1, 0, 1);
    CaseModel nan_pos = m;
    nan_pos.particles.pos[3 * 7 + 2] = std::nan("");
    std::string e = refusal(nan_pos);
    EXPECT_NE(e.find("case.h5: particle id 7"), std::string::npos) << e;
    EXPECT_NE(e.find("position"), std::string::npos) << e;
    CaseModel nan_rho = m;
    nan_rho.particles.rho[12] = std::nanf("");
    e = refusal(nan_rho);
    EXPECT_NE(e.find("particle id 12"), std::string::npos) << e;
    EXPECT_NE(e.find("density"), std::string::npos) << e;
    CaseModel far = m;
    far.particles.pos[3 * 20] = 1.3e6;
    far.particles.pos[3 * 21] = 1e6;
    e = refusal(far);
    EXPECT_NE(e.find("particle id 20"), std::string::npos) << e;
    EXPECT_NE(e.find("outside the case domain"), std::string::npos) << e;
    EXPECT_NE(e.find("and 1 more"), std::string::npos) << e;
    EXPECT_EQ(refusal(m), "no error") << "the same case without the faults runs";
}

// Issue 17, item 5 (checkpoint): a NaN in the saved state is refused before load_state
// (ODE aborts on a NaN quaternion; the SPH state would run on and write NaN).
TEST(RunLoop, NonFiniteCheckpointStateIsRefusedBeforeTheRestart) {
    FakeRun r;
    ASSERT_EQ(r.run({}, false, 0.05).status, RunStatus::Finished);
    const fs::path ckpt = r.out() / "checkpoint.h5";
    {
        h5::File f = h5::File::open_update(ckpt.string());
        auto pos = f.read<double>("/sim/particles/pos", 3);
        pos[3 * 9 + 2] = std::numeric_limits<double>::infinity();
        f.write("/sim/particles/pos", pos, 3);
        f.save();
    }
    try {
        r.run({}, true, 0.1);
        FAIL() << "expected RunError";
    } catch (const RunError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("checkpoint.h5: /sim/particles/pos row 9 is not a finite number"), std::string::npos) << m;
    }
    EXPECT_FALSE(fs::exists(r.out() / "part_0003.h5"));
}
