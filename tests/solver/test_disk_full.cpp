// Issue 17, item 1 and its acceptance: a disk that fills up during `surge gencase` and
// `surge run` (a small tmpfs, frequent output). Before, both printed the right error and
// then died with SIGSEGV in HDF5's exit handler, left a 0-byte run_summary.json and
// renamed failed writes into place (a 0-byte parts.pvd, a truncated part_NNNN.vtu, an
// unreadable "last good" part file). Now, at every size: no signal, exit status 3 (or 0
// when it fits), every file present whole and readable, and after space is freed
// `--restart` continues to the same bytes as a run that never stopped.
//
// Needs to mount a tmpfs in a private mount namespace (root, or CAP_SYS_ADMIN); skipped
// with a message otherwise.
#include "test_support.hpp"

#include "surge/core/h5.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sched.h>
#include <sys/mount.h>
#include <tinyxml2.h>
#include <vtkNew.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

using namespace surge;
namespace fs = std::filesystem;

namespace {

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// This process gets its own mount namespace (ctest runs each test in its own process),
// so the tmpfs is seen by the surge processes it starts and vanishes with it.
bool enter_private_mounts(std::string& why) {
    if (unshare(CLONE_NEWNS) != 0) {
        why = std::string("cannot make a private mount namespace (unshare: ") + std::strerror(errno) +
              "); run as root to test a full disk";
        return false;
    }
    if (mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0) {
        why = std::string("cannot make mounts private: ") + std::strerror(errno);
        return false;
    }
    return true;
}

struct Tmpfs {
    fs::path dir;
    Tmpfs(const fs::path& d, long kib) : dir(d) {
        fs::create_directories(dir);
        const std::string opt = "size=" + std::to_string(kib) + "k";
        if (mount("tmpfs", dir.c_str(), "tmpfs", 0, opt.c_str()) != 0)
            throw std::runtime_error("mount tmpfs: " + std::string(std::strerror(errno)));
    }
    void grow(long kib) {
        const std::string opt = "size=" + std::to_string(kib) + "k";
        if (mount("tmpfs", dir.c_str(), "tmpfs", MS_REMOUNT, opt.c_str()) != 0)
            throw std::runtime_error("remount tmpfs: " + std::string(std::strerror(errno)));
    }
    ~Tmpfs() { umount2(dir.c_str(), MNT_DETACH); }
};

// floating_box2d_coarse with an in-run gauge, so that every kind of output is written.
fs::path case_xml(const test::TempDir& d) {
    std::string xml = test::read_file(test::example("floating_box2d_coarse.xml"));
    const std::string gauges = R"(<special>
            <gauges>
                <swl name="level">
                    <computedt value="0.002" />
                    <point0 x="0.1" y="0" z="0" />
                    <point2 x="0.1" y="0" z="0.2" />
                    <pointdp value="0.005" />
                </swl>
            </gauges>)";
    xml.replace(xml.find("<special>"), 9, gauges);
    const fs::path p = d / "case_Def.xml";
    test::write_file(p, xml);
    return p;
}

const std::string kRun = " --threads 1 --tout 0.002 --tmax 0.2";

// "out/part_0007.vtu (at step 93; last good part file: .../part_0006.h5 (t = ...)" from
// the run's message, for the record of what happened at each size.
std::string where_it_stopped(const std::string& output) {
    const auto e = output.find("surge run: error: ");
    if (e == std::string::npos) return "?";
    const std::string line = output.substr(e + 18, output.find('\n', e) - e - 18);
    const auto colon = line.find(": ");
    const auto at = line.find("(at step ");
    const auto good = line.find("part_", line.find("last good part file: "));
    return fs::path(line.substr(0, colon)).filename().string() + ", " +
           line.substr(at + 1, line.find(';', at) - at - 1) + ", last good " + line.substr(good, 12);
}

// Every file under out/ is whole: HDF5 files pass their checksum, VTK and .pvd files parse,
// JSON parses, CSV and log lines end with a newline and CSV rows have the header's cells.
void expect_all_whole(const fs::path& out, const std::string& where) {
    for (const auto& e : fs::recursive_directory_iterator(out)) {
        if (!e.is_regular_file()) continue;
        const fs::path p = e.path();
        const std::string name = p.filename().string(), ext = p.extension().string();
        SCOPED_TRACE(where + ": " + p.string());
        EXPECT_EQ(name.find(".tmp"), std::string::npos) << "a temporary was left";
        if (ext == ".h5") {
            EXPECT_NO_THROW(h5::File::open_read(p.string()));
        } else if (ext == ".vtu") {
            vtkNew<vtkXMLUnstructuredGridReader> r;
            r->SetFileName(p.c_str());
            r->Update();
            EXPECT_GT(r->GetOutput()->GetNumberOfPoints(), 0);
        } else if (ext == ".pvd") {
            tinyxml2::XMLDocument doc;
            EXPECT_EQ(doc.LoadFile(p.c_str()), tinyxml2::XML_SUCCESS);
        } else if (ext == ".json") {
            EXPECT_NO_THROW(nlohmann::json::parse(test::read_file(p)));
        } else if (ext == ".csv" || ext == ".log") {
            const std::string s = test::read_file(p);
            EXPECT_TRUE(s.empty() || s.back() == '\n') << "ends in half a line";
            if (ext == ".csv" && !s.empty()) {
                std::istringstream in(s);
                std::string line;
                std::getline(in, line);
                const auto cells = std::count(line.begin(), line.end(), ',');
                while (std::getline(in, line)) EXPECT_EQ(std::count(line.begin(), line.end(), ','), cells) << line;
            }
        } else {
            EXPECT_TRUE(name == ".lock" || name == ".reserve") << "unexpected file";
        }
    }
}

// The checkpoints of two runs hold the same solver state (their bytes differ only by the
// wall seconds they record): what a further --restart would continue from.
void expect_same_state(const fs::path& a, const fs::path& b) {
    const h5::File fa = h5::File::open_read(a.string()), fb = h5::File::open_read(b.string());
    EXPECT_EQ(fa.attr_double("/", "time"), fb.attr_double("/", "time"));
    EXPECT_EQ(fa.attr_int("/", "step"), fb.attr_int("/", "step"));
    for (const char* d : {"/sim/pos", "/sim/vel"}) EXPECT_TRUE(fa.read<double>(d, 2) == fb.read<double>(d, 2)) << d;
    for (const char* d : {"/sim/scalars", "/sim/floating"}) EXPECT_TRUE(fa.read<double>(d) == fb.read<double>(d)) << d;
    EXPECT_TRUE(fa.read<float>("/sim/rho") == fb.read<float>("/sim/rho"));
    EXPECT_TRUE(fa.read<std::uint64_t>("/sim/counters") == fb.read<std::uint64_t>("/sim/counters"));
}

}  // namespace

TEST(DiskFull, AtSevenSizesNoSignalWholeFilesAndAnIdenticalRestart) {
    std::string why;
    if (!enter_private_mounts(why)) GTEST_SKIP() << why;
    test::TempDir d;
    const fs::path xml = case_xml(d);
    // The run that never stopped, on the ordinary disk.
    ASSERT_EQ(test::run_surge("gencase " + q(xml) + " " + q(d / "ref") + " --quiet").exit_code, 0);
    const auto ref = test::run_surge("run " + q(d / "ref") + kRun);
    ASSERT_EQ(ref.exit_code, 0) << ref.output;
    const fs::path ref_out = d / "ref" / "out";
    int run_full = 0, gencase_full = 0;
    for (long kib : {3584L, 4096L, 4608L, 5120L, 6144L, 7168L, 8192L}) {
        const std::string where = std::to_string(kib) + " KiB";
        SCOPED_TRACE(where);
        Tmpfs disk(d / ("fs" + std::to_string(kib)), kib);
        const fs::path c = disk.dir / "case";
        const auto g = test::run_surge("gencase " + q(xml) + " " + q(c) + " --quiet");
        EXPECT_EQ(g.signal, 0) << g.output;
        if (g.exit_code != 0) {   // gencase itself ran out of space: nothing half made
            ++gencase_full;
            EXPECT_EQ(g.exit_code, 3) << g.output;
            EXPECT_TRUE(fs::is_empty(disk.dir)) << "gencase left a folder behind";
            continue;
        }
        const auto r = test::run_surge("run " + q(c) + kRun);
        EXPECT_EQ(r.signal, 0) << r.output;
        if (r.exit_code == 0) {
            expect_all_whole(c / "out", where);
            continue;   // it all fitted
        }
        ++run_full;
        std::cerr << "disk full at " << where << ": the run stopped writing " << where_it_stopped(r.output) << "\n";
        EXPECT_EQ(r.exit_code, 3) << r.output;
        EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("last good part file: "), std::string::npos) << r.output;
        expect_all_whole(c / "out", where);
        const auto summary = nlohmann::json::parse(test::read_file(c / "out" / "run_summary.json"));
        EXPECT_EQ(summary["status"], "failed");
        // Space freed: the restart continues as if nothing had happened.
        disk.grow(65536);
        const auto again = test::run_surge("run " + q(c) + " --restart" + kRun);
        ASSERT_EQ(again.exit_code, 0) << again.output;
        expect_all_whole(c / "out", where + ", restarted");
        for (const auto& e : fs::directory_iterator(ref_out)) {
            const std::string n = e.path().filename().string();
            if (n == "run.log" || n == "run_summary.json" || n == "checkpoint.h5") continue;   // wall times (the state: below)
            if (e.is_directory()) {
                for (const auto& f : fs::directory_iterator(e.path()))
                    EXPECT_TRUE(test::read_file(f.path()) == test::read_file(c / "out" / n / f.path().filename())) << n << "/" << f.path().filename();
                continue;
            }
            EXPECT_TRUE(test::read_file(e.path()) == test::read_file(c / "out" / n)) << n << " differs from the uninterrupted run";
        }
        expect_same_state(ref_out / "checkpoint.h5", c / "out" / "checkpoint.h5");
    }
    EXPECT_EQ(run_full, 7) << "every size must fill up during the run (choose the case so)";
    // Smaller still, gencase itself runs out of space (case.h5 or the preview): exit 3 and
    // nothing left, not even its hidden staging folder.
    for (long kib : {48L, 80L}) {   // case.h5 (64 kB) does not fit; it does, the preview not
        SCOPED_TRACE(std::to_string(kib) + " KiB, gencase");
        Tmpfs disk(d / ("small" + std::to_string(kib)), kib);
        const auto g = test::run_surge("gencase " + q(xml) + " " + q(disk.dir / "case") + " --quiet");
        EXPECT_EQ(g.signal, 0) << g.output;
        EXPECT_EQ(g.exit_code, 3) << g.output;
        EXPECT_NE(g.output.find("No space left on device"), std::string::npos) << g.output;
        EXPECT_TRUE(fs::is_empty(disk.dir)) << "gencase left something behind";
        ++gencase_full;
    }
    std::cerr << "disk full: gencase ran out of space at " << gencase_full << " sizes, the run at " << run_full << "\n";
}
