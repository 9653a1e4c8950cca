// `surge run` end to end with the real solver on a small 2-D dam break (a moving flow, so
// that any lost or reordered bit shows): output files, --threads 1 vs 2, SIGINT and
// --tmax then --restart bit-identity, errors for bad case folders, and a forced blow-up.
#include "test_cases.hpp"
#include "test_support.hpp"

#include "surge/core/case_file.hpp"
#include "surge/core/h5.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

using namespace surge;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Column 0.1 x 0.2 m in a 0.4 x 0.25 m tank, dp = 0.01: ~200 fluid particles, dt ~ 1e-4 s.
CaseModel small_dam_break() {
    CaseModel m = test::dam_break_2d(0.1, 0.4, 0.25, 0.01);
    m.parameters.time_max = 0.02;
    m.parameters.time_out = 0.005;
    return m;
}

fs::path make_case(const test::TempDir& d, const std::string& name, const CaseModel& m) {
    const fs::path c = d / name;
    fs::create_directories(c);
    write_case_file((c / kCaseFileName).string(), m);
    return c;
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// The datasets of two part files, compared value for value (bit patterns via bytes).
void expect_same_part(const fs::path& a, const fs::path& b) {
    SCOPED_TRACE(a.filename().string());
    h5::File fa = h5::File::open_read(a.string()), fb = h5::File::open_read(b.string());
    EXPECT_EQ(fa.attr_double("/", "time"), fb.attr_double("/", "time"));
    EXPECT_EQ(fa.attr_int("/", "step"), fb.attr_int("/", "step"));
    EXPECT_EQ(fa.read<std::uint32_t>("/particles/id"), fb.read<std::uint32_t>("/particles/id"));
    const auto pa = fa.read<double>("/particles/pos", 3), pb = fb.read<double>("/particles/pos", 3);
    ASSERT_EQ(pa.size(), pb.size());
    EXPECT_EQ(std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(double)), 0) << "pos differs";
    for (const char* f : {"/particles/rho", "/particles/press"}) {
        const auto xa = fa.read<float>(f), xb = fb.read<float>(f);
        ASSERT_EQ(xa.size(), xb.size());
        EXPECT_EQ(std::memcmp(xa.data(), xb.data(), xa.size() * 4), 0) << f << " differs";
    }
    const auto va = fa.read<float>("/particles/vel", 3), vb = fb.read<float>("/particles/vel", 3);
    ASSERT_EQ(va.size(), vb.size());
    EXPECT_EQ(std::memcmp(va.data(), vb.data(), va.size() * 4), 0) << "vel differs";
    // And the files as a whole: part files hold no timestamps.
    EXPECT_TRUE(slurp(a) == slurp(b)) << "file bytes differ";
}

std::string part(int k) {
    char b[32];
    std::snprintf(b, sizeof b, "part_%04d.h5", k);
    return b;
}

int count_parts(const fs::path& out) {
    int n = 0;
    while (fs::exists(out / part(n))) ++n;
    return n;
}

}  // namespace

TEST(RunCli, WritesPartsVtuPvdLogAndSummary) {
    test::TempDir d;
    const CaseModel m = small_dam_break();
    const fs::path c = make_case(d, "dam", m);
    const auto r = test::run_surge("run " + q(c) + " --threads 2");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("particle-steps/s"), std::string::npos) << r.output;
    const fs::path out = c / "out";
    ASSERT_EQ(count_parts(out), 5) << "t = 0, 0.005, ..., 0.02";
    {
        // The flow moves (so the bit-identity tests below compare something): the column
        // top starts in free fall, |v| ~ g t = 0.2 m/s at t = 0.02 s; allow a factor 4
        // either way (the toe is pushed by pressure, the top slowed by it).
        h5::File f = h5::File::open_read((out / part(4)).string());
        const auto v = f.read<float>("/particles/vel", 3);
        const auto type = f.read<std::uint8_t>("/particles/type");
        double vmax = 0;
        for (std::size_t i = 0; i < type.size(); ++i)
            if (type[i] == 3)
                vmax = std::max(vmax, std::hypot(double(v[3 * i]), double(v[3 * i + 2])));
        EXPECT_GT(vmax, 0.25 * 9.81 * 0.02);
        EXPECT_LT(vmax, 4 * 9.81 * 0.02);
    }
    for (int k = 0; k < 5; ++k) {
        h5::File f = h5::File::open_read((out / part(k)).string());
        EXPECT_NEAR(f.attr_double("/", "time"), k * 0.005, 2e-4) << "within one dt of k TimeOut";
        const auto id = f.read<std::uint32_t>("/particles/id");
        EXPECT_EQ(id.size(), m.particles.size());
        EXPECT_TRUE(std::is_sorted(id.begin(), id.end())) << "part files are in id order";
        EXPECT_TRUE(fs::exists(out / ("part_000" + std::to_string(k) + ".vtu")));
    }
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile((out / "parts.pvd").c_str()), tinyxml2::XML_SUCCESS);
    int n = 0;
    for (auto* ds = doc.FirstChildElement("VTKFile")->FirstChildElement("Collection")
                        ->FirstChildElement("DataSet");
         ds; ds = ds->NextSiblingElement())
        ++n;
    EXPECT_EQ(n, 5);
    const auto j = nlohmann::json::parse(slurp(out / "run_summary.json"));
    EXPECT_EQ(j["status"], "finished");
    EXPECT_EQ(j["threads"], 2);
    EXPECT_EQ(j["particles"], m.particles.size());
    EXPECT_GT(j["steps"].get<int>(), 50);   // dt <= 0.2 h / c0 ~ 1e-4 s: >= 100 steps for 0.02 s
    EXPECT_GT(j["pair_interactions_per_second"].get<double>(), 0);
    EXPECT_GT(j["memory_per_particle_bytes"].get<double>(), 0);
    EXPECT_TRUE(fs::exists(out / "excluded.csv"));
    EXPECT_TRUE(fs::exists(out / "checkpoint.h5"));
    EXPECT_NE(slurp(out / "run.log").find("threads 2"), std::string::npos);

    const auto novtk = test::run_surge("run " + q(c) + " --no-vtk --tmax 0.01");
    ASSERT_EQ(novtk.exit_code, 0) << novtk.output;
    EXPECT_TRUE(fs::exists(out / part(2)));
    EXPECT_FALSE(fs::exists(out / "part_0000.vtu"));
    EXPECT_FALSE(fs::exists(out / "parts.pvd"));
    EXPECT_TRUE(fs::exists(c / "out.old-1" / part(4))) << "the first run was moved aside";
}

TEST(RunCli, OneAndTwoThreadsGiveBitIdenticalParts) {
    test::TempDir d;
    const fs::path a = make_case(d, "a", small_dam_break()), b = make_case(d, "b", small_dam_break());
    ASSERT_EQ(test::run_surge("run " + q(a) + " --threads 1 --no-vtk").exit_code, 0);
    ASSERT_EQ(test::run_surge("run " + q(b) + " --threads 2 --no-vtk").exit_code, 0);
    ASSERT_EQ(count_parts(a / "out"), 5);
    for (int k = 0; k < 5; ++k) expect_same_part(a / "out" / part(k), b / "out" / part(k));
}

TEST(RunCli, TmaxThenRestartWithLargerTmaxIsBitIdentical) {
    test::TempDir d;
    const fs::path a = make_case(d, "a", small_dam_break()), b = make_case(d, "b", small_dam_break());
    ASSERT_EQ(test::run_surge("run " + q(a) + " --no-vtk --threads 2").exit_code, 0);
    // 0.0123 is not an output time: the first run ends between outputs.
    ASSERT_EQ(test::run_surge("run " + q(b) + " --no-vtk --threads 2 --tmax 0.0123").exit_code, 0);
    EXPECT_EQ(count_parts(b / "out"), 3);
    const auto r = test::run_surge("run " + q(b) + " --no-vtk --threads 1 --restart");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    ASSERT_EQ(count_parts(b / "out"), 5);
    for (int k = 0; k < 5; ++k) expect_same_part(a / "out" / part(k), b / "out" / part(k));
    EXPECT_EQ(slurp(a / "out" / "excluded.csv"), slurp(b / "out" / "excluded.csv"));
}

TEST(RunCli, SigintThenRestartIsBitIdentical) {
    test::TempDir d;
    CaseModel m = small_dam_break();
    m.parameters.time_max = 100;   // long enough never to finish before the signal
    const fs::path c = make_case(d, "c", m);
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        const std::string exe = test::surge_exe(), dir = c.string();
        std::freopen("/dev/null", "w", stdout);
        execl(exe.c_str(), exe.c_str(), "run", dir.c_str(), "--no-vtk", "--threads", "2",
              static_cast<char*>(nullptr));
        _exit(127);
    }
    // Wait for a few outputs, then interrupt (mid-interval, wherever the step is).
    for (int i = 0; i < 6000 && !fs::exists(c / "out" / part(3)); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    ASSERT_TRUE(fs::exists(c / "out" / part(3)));
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    kill(pid, SIGINT);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
    EXPECT_NE(slurp(c / "out" / "run.log").find("interrupted by SIGINT"), std::string::npos);
    EXPECT_EQ(nlohmann::json::parse(slurp(c / "out" / "run_summary.json"))["status"], "interrupted");
    const double tc = h5::File::open_read((c / "out" / "checkpoint.h5").string()).attr_double("/", "time");
    // Continue to two outputs past the checkpoint; compare with one uninterrupted run.
    const int last = static_cast<int>(std::floor(tc / 0.005)) + 2;
    const std::string tmax = std::to_string(last * 0.005);
    const auto r = test::run_surge("run " + q(c) + " --no-vtk --restart --tmax " + tmax);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    CaseModel whole = small_dam_break();
    const fs::path u = make_case(d, "u", whole);
    ASSERT_EQ(test::run_surge("run " + q(u) + " --no-vtk --tmax " + tmax).exit_code, 0);
    ASSERT_EQ(count_parts(u / "out"), last + 1);
    ASSERT_EQ(count_parts(c / "out"), last + 1);
    for (int k = 0; k <= last; ++k) expect_same_part(u / "out" / part(k), c / "out" / part(k));
}

TEST(RunCli, BadCaseFoldersGiveOneLineErrors) {
    test::TempDir d;
    auto check = [](const test::CommandResult& r, const std::string& needle) {
        EXPECT_EQ(r.exit_code, 1) << r.output;
        EXPECT_NE(r.output.find(needle), std::string::npos) << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
        EXPECT_EQ(r.output.rfind("surge: error: ", 0), 0u) << r.output;
    };
    check(test::run_surge("run " + q(d / "missing")), "no such case folder");
    fs::create_directories(d / "empty");
    check(test::run_surge("run " + q(d / "empty")), "not a case folder");
    test::write_file(d / "junk" / "case.h5", "junk");
    check(test::run_surge("run " + q(d / "junk")), "not an HDF5 file");
    const fs::path c = make_case(d, "ok", small_dam_break());
    check(test::run_surge("run " + q(c) + " --restart"), "no checkpoint to restart from");
}

TEST(RunCli, BlowUpNamesStepParticleAndLastGoodPart) {
    test::TempDir d;
    CaseModel m = small_dam_break();
    // A fixed dt 50 times the CFL limit (0.2 h / c0 ~ 1e-4 s): the explicit scheme diverges.
    m.parameters.dt_fixed = 5e-3;
    m.parameters.time_out = 0.01;
    m.parameters.time_max = 10;
    const fs::path c = make_case(d, "boom", m);
    const auto r = test::run_surge("run " + q(c) + " --no-vtk");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("blow-up at step"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("particle id"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("last good part file: "), std::string::npos) << r.output;
    EXPECT_NE(slurp(c / "out" / "run.log").find("blow-up at step"), std::string::npos);
    const auto j = nlohmann::json::parse(slurp(c / "out" / "run_summary.json"));
    EXPECT_EQ(j["status"], "failed");
    // Every exclusion counted by the solver is in excluded.csv, including those of the
    // step that blew up (header + one line each).
    const std::string csv = slurp(c / "out" / "excluded.csv");
    EXPECT_EQ(static_cast<long>(std::count(csv.begin(), csv.end(), '\n')),
              j["excluded"].get<long>() + 1);
    // The parts written before it read back whole.
    h5::File f = h5::File::open_read((c / "out" / part(0)).string());
    EXPECT_EQ(f.read<std::uint32_t>("/particles/id").size(), m.particles.size());
}

namespace {
// `surge run ARGS...` in the background (stdout to /dev/null); the caller waits for it.
pid_t start_surge(const std::vector<std::string>& args) {
    const pid_t pid = fork();
    if (pid == 0) {
        const std::string exe = test::surge_exe();
        std::vector<char*> argv{const_cast<char*>(exe.c_str())};
        for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
        argv.push_back(nullptr);
        std::freopen("/dev/null", "w", stdout);
        execv(exe.c_str(), argv.data());
        _exit(127);
    }
    return pid;
}

bool wait_for(const fs::path& p) {
    for (int i = 0; i < 6000 && !fs::exists(p); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return fs::exists(p);
}
}  // namespace

// Issue 17, item 2: a second `surge run` on a case moved out/ aside while the first kept
// writing into the new one, mixing both runs' parts; both exited 0. Now out/.lock (pid,
// host) refuses the second (exit 4) and writers into the case folder alike, and a lock
// left by a dead process is reported and taken over.
TEST(RunCli, ASecondRunOnTheSameCaseIsRefusedWhileTheFirstRuns) {
    test::TempDir d;
    CaseModel m = small_dam_break();
    m.parameters.time_max = 100;
    const fs::path c = make_case(d, "c", m);
    const pid_t first = start_surge({"run", c.string(), "--no-vtk", "--threads", "1"});
    ASSERT_GT(first, 0);
    ASSERT_TRUE(wait_for(c / "out" / part(2)));
    const auto second = test::run_surge("run " + q(c) + " --no-vtk --threads 1 --tmax 0.01");
    EXPECT_EQ(second.exit_code, 4) << second.output;
    EXPECT_NE(second.output.find("is in use by surge run (pid " + std::to_string(first) + " on host "),
              std::string::npos)
        << second.output;
    EXPECT_EQ(std::count(second.output.begin(), second.output.end(), '\n'), 1) << second.output;
    EXPECT_FALSE(fs::exists(c / "out.old-1")) << "the running output was moved aside";
    // (--tmax: without the lock, as at 89becb8, the restart would run on to TimeMax 100.)
    const auto restart = test::run_surge("run " + q(c) + " --restart --no-vtk --tmax 0.02");
    EXPECT_EQ(restart.exit_code, 4) << restart.output;
    const auto vtk = test::run_surge("post vtk " + q(c));   // writes into CASEDIR/post/vtk
    EXPECT_EQ(vtk.exit_code, 4) << vtk.output;
    const auto vtk_out = test::run_surge("post vtk " + q(c) + " -o " + q(d / "elsewhere"));
    EXPECT_EQ(vtk_out.exit_code, 0) << "reading the parts written so far is fine: " << vtk_out.output;
    const auto energy_in = test::run_surge("post energy " + q(c) + " -o " + q(c / "energy.csv"));
    EXPECT_EQ(energy_in.exit_code, 4) << energy_in.output;
    const auto energy_out = test::run_surge("post energy " + q(c) + " -o " + q(d / "energy.csv"));
    EXPECT_EQ(energy_out.exit_code, 0) << energy_out.output;
    kill(first, SIGINT);
    int status = 0;
    waitpid(first, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
    EXPECT_FALSE(fs::exists(c / "out" / ".lock")) << "released at the end";
    // The part files are one run's: steps and times rise with the index.
    long long step = -1;
    double t = -1;
    for (int k = 0; fs::exists(c / "out" / part(k)); ++k) {
        h5::File f = h5::File::open_read((c / "out" / part(k)).string());
        EXPECT_GT(f.attr_int("/", "step"), step) << part(k);
        EXPECT_GT(f.attr_double("/", "time"), t) << part(k);
        step = f.attr_int("/", "step");
        t = f.attr_double("/", "time");
    }
    // A lock file whose owner is gone (kill -9, a crash) is stale: taken over and said so.
    test::write_file(c / "out" / ".lock", "pid 999999\nhost gone\ncommand surge run\nsince 2020-01-01T00:00:00Z\n");
    const auto after = test::run_surge("run " + q(c) + " --no-vtk --tmax 0.005");
    EXPECT_EQ(after.exit_code, 0) << after.output;
    EXPECT_NE(after.output.find("stale lock"), std::string::npos) << after.output;
    EXPECT_NE(after.output.find("pid 999999 on host gone"), std::string::npos) << after.output;
    EXPECT_FALSE(fs::exists(c / "out" / ".lock"));
}

// Issue 17, item 10: --threads 100000 segfaulted in GOMP_parallel (the coarse founding
// flume of the report, 18,844 particles; the 592 of small_dam_break did not crash).
TEST(RunCli, MoreThreadsThanCoresAreClampedToTheCores) {
    test::TempDir d;
    const fs::path c = d / "c";
    ASSERT_EQ(test::run_surge("gencase " + q(test::example("flume2d_coarse.xml")) + " " + q(c) + " --quiet").exit_code, 0);
    const auto r = test::run_surge("run " + q(c) + " --no-vtk --tmax 0.001 --threads 100000");
    EXPECT_EQ(r.signal, 0) << r.output;
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("--threads 100000 is more than the"), std::string::npos) << r.output;
    const auto j = nlohmann::json::parse(slurp(c / "out" / "run_summary.json"));
    EXPECT_GE(j["threads"].get<int>(), 1);
    EXPECT_LE(j["threads"].get<unsigned>(), std::max(1u, std::thread::hardware_concurrency()));
    const auto huge = test::run_surge("run " + q(c) + " --threads 1e12");
    EXPECT_EQ(huge.exit_code, 2) << huge.output;
}

// Issue 17, item 5 with the real solver: NaN positions or densities aborted in ODE or ran
// on writing NaN; a particle far out ended "finished" with no particles or bad_alloc.
// Now each is one line naming case.h5 and the particle, before the first step.
TEST(RunCli, NonFiniteOrFarParticlesAreReportedBeforeTheFirstStep) {
    test::TempDir d;
    const CaseModel good = small_dam_break();
    std::size_t fluid = 0, wall = 0;
    while (good.particles.type[fluid] != ParticleType::Fluid) ++fluid;
    while (good.particles.type[wall] == ParticleType::Fluid) ++wall;
    struct Fault {
        const char* name;
        std::function<void(ParticleArrays&)> apply;
        const char* what;
    };
    const std::vector<Fault> faults = {
        {"nan_wall_pos", [&](ParticleArrays& p) { p.pos[3 * wall] = std::nan(""); }, "position"},
        {"nan_fluid_pos", [&](ParticleArrays& p) { p.pos[3 * fluid + 2] = std::nan(""); }, "position"},
        {"nan_rho", [&](ParticleArrays& p) { p.rho[fluid] = std::nanf(""); }, "density"},
        {"far_1e6", [&](ParticleArrays& p) { p.pos[3 * fluid] = 1e6; }, "outside the case domain"},
        {"far_1.3e6", [&](ParticleArrays& p) { p.pos[3 * fluid] = 1.3e6; }, "outside the case domain"},
    };
    for (const Fault& f : faults) {
        CaseModel m = good;
        f.apply(m.particles);
        const fs::path c = make_case(d, f.name, m);
        const auto r = test::run_surge("run " + q(c) + " --no-vtk");
        EXPECT_EQ(r.signal, 0) << f.name << ": " << r.output;
        EXPECT_EQ(r.exit_code, 1) << f.name << ": " << r.output;
        EXPECT_NE(r.output.find((c / "case.h5").string() + ": particle id "), std::string::npos) << f.name << ": " << r.output;
        EXPECT_NE(r.output.find(f.what), std::string::npos) << f.name << ": " << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << f.name << ": " << r.output;
        EXPECT_FALSE(fs::exists(c / "out" / part(0))) << f.name;
    }
    // And a NaN written into the checkpoint's solver state.
    const fs::path c = make_case(d, "ckpt", good);
    ASSERT_EQ(test::run_surge("run " + q(c) + " --no-vtk --tmax 0.005").exit_code, 0);
    {
        h5::File f = h5::File::open_update((c / "out" / "checkpoint.h5").string());
        auto rho = f.read<float>("/sim/rho");
        rho[3] = std::nanf("");
        f.write("/sim/rho", rho);
        f.save();
    }
    const auto r = test::run_surge("run " + q(c) + " --no-vtk --restart --tmax 0.01");
    EXPECT_EQ(r.signal, 0) << r.output;
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("checkpoint.h5: /sim/rho row 3 is not a finite number"), std::string::npos) << r.output;
}

// Issue 17, item 13 end to end: 9 of 24 case.h5 files with a byte flipped ran as if
// nothing had happened. Now each is refused at read, in one line naming the file.
TEST(RunCli, ACaseFileWithAFlippedByteIsRefused) {
    test::TempDir d;
    const fs::path c = make_case(d, "c", small_dam_break());
    const std::string bytes = slurp(c / "case.h5");
    const std::size_t body = 512;   // the checksum header's padding aside
    for (int k = 0; k < 24; ++k) {
        std::string b = bytes;
        const std::size_t at = body + (bytes.size() - body) * static_cast<std::size_t>(k) / 24 + 7;
        b[at] = static_cast<char>(b[at] ^ 0x10);
        test::write_file(c / "case.h5", b);
        const auto r = test::run_surge("run " + q(c) + " --no-vtk --tmax 0.002");
        EXPECT_EQ(r.exit_code, 1) << "byte " << at << ": " << r.output;
        EXPECT_NE(r.output.find((c / "case.h5").string()), std::string::npos) << "byte " << at << ": " << r.output;
        EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << "byte " << at << ": " << r.output;
        EXPECT_FALSE(fs::exists(c / "out" / part(0))) << "byte " << at;
    }
}
