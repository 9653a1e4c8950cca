#include "fuzz_targets.hpp"

#include "surge/core/case_file.hpp"
#include "surge/core/errors.hpp"
#include "surge/core/h5.hpp"
#include "surge/core/h5_checksum.hpp"
#include "surge/gencase/gencase.hpp"
#include "surge/gencase/shape.hpp"
#include "surge/post/parts.hpp"
#include "surge/solver/run/checkpoint.hpp"
#include "surge/solver/run/part_output.hpp"
#include "surge/solver/run/run_loop.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <typeinfo>

namespace surge::fuzz {
namespace fs = std::filesystem;

namespace {
fs::path g_scratch = fs::temp_directory_path();

fs::path scratch(const char* name) {
    return g_scratch / ("surge-fuzz-" + std::to_string(::getpid()) + "-" + name);
}

fs::path write_input(const char* name, const std::uint8_t* data, std::size_t size) {
    const fs::path p = scratch(name);
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return p;
}

// The expected refusals pass; anything else is a defect and aborts (a finding).
template <class F>
void expect_surge_errors_only(const char* target, F f) {
    try {
        f();
    } catch (const InputError&) {
    } catch (const RunError&) {
    } catch (const std::exception& e) {
        std::cerr << "surge_fuzz " << target << ": unexpected " << typeid(e).name() << ": " << e.what() << "\n";
        std::abort();
    }
}

// A small 2-D tank: boundary rows and a block of water, with the constants resolved.
CaseModel small_tank() {
    CaseModel m;
    m.name = "fuzz";
    m.dim = 2;
    m.dp = 0.02;
    m.constants.h = 0.0339;
    m.constants.hswl = 0.1;
    m.constants.cs0 = m.constants.speedsound = 20;
    m.constants.b = 20 * 20 * 1000 / 7.0;
    m.constants.massfluid = m.constants.massbound = 0.4;
    m.parameters.time_max = 0.01;
    m.parameters.time_out = 0.005;
    m.domain.min = Vec3(-0.1, 0, -0.1);
    m.domain.max = Vec3(0.5, 0, 0.5);
    std::uint32_t id = 0;
    for (int i = -3; i < 23; ++i)
        for (int k = -3; k < 0; ++k)
            m.particles.push_back(id++, Vec3(0.01 + 0.02 * i, 0, 0.01 + 0.02 * k), Vec3::Zero(), 1000, 0.4f,
                                  ParticleType::Fixed, 11, Vec3(0, 0, 1));
    for (int i = 0; i < 8; ++i)
        for (int k = 0; k < 5; ++k)
            m.particles.push_back(id++, Vec3(0.01 + 0.02 * i, 0, 0.01 + 0.02 * k), Vec3::Zero(), 1000, 0.4f,
                                  ParticleType::Fluid, 1, Vec3::Zero());
    return m;
}

// --- case XML: the whole of gencase up to the model (XML, numbers, lattice, drawing) ---
void run_xml(const std::uint8_t* data, std::size_t size) {
    const fs::path p = write_input("case_Def.xml", data, size);
    expect_surge_errors_only("xml", [&] {
        gencase::Options o;
        o.quiet = true;
        gencase::generate_case(p.string(), o);
    });
}

// The examples at three times their dp (a ninth of the particles in 2-D), so that an input
// takes milliseconds, not seconds; the 3-D flumes (1.6 and 9 million particles) left out.
std::vector<fs::path> seed_xml(const fs::path& dir) {
    std::vector<fs::path> out;
    const fs::path examples = fs::path(SURGE_SOURCE_DIR) / "examples";
    for (const auto& e : fs::directory_iterator(examples)) {
        const std::string name = e.path().filename().string();
        if (e.path().extension() != ".xml" || name.find("flume3d") != std::string::npos) continue;
        std::ifstream in(e.path());
        std::stringstream text;
        text << in.rdbuf();
        std::string xml = text.str();
        const auto at = xml.find("dp=\"", xml.find("<definition"));
        if (at != std::string::npos) {
            const auto end = xml.find('"', at + 4);
            const double dp = std::strtod(xml.substr(at + 4, end - at - 4).c_str(), nullptr);
            char buf[32];
            std::snprintf(buf, sizeof buf, "%.6g", 3 * dp);
            xml.replace(at + 4, end - at - 4, buf);
        }
        const fs::path to = dir / name;
        std::ofstream(to) << xml;
        out.push_back(to);
    }
    std::sort(out.begin(), out.end());
    // A floating cube from an STL file (binary-free ASCII STL beside the seed), dp 0.02.
    gencase::write_stl_box((dir / "cube.stl").string(), Vec3(0.1, 0.1, 0.1), Vec3(0.06, 0.06, 0.06));
    const fs::path stl = dir / "stl_floating.xml";
    std::ofstream(stl) << R"(<?xml version="1.0" ?>
<case><casedef>
  <constantsdef><coefh value="1.0" /></constantsdef>
  <geometry>
    <definition dp="0.02"><pointmin x="0" y="0" z="0" /><pointmax x="0.3" y="0.3" z="0.3" /></definition>
    <commands><mainlist>
      <setmkfluid mk="0" />
      <drawbox><boxfill>solid</boxfill><point x="0.2" y="0.2" z="0" /><size x="0.08" y="0.08" z="0.08" /></drawbox>
      <setmkbound mk="3" />
      <drawfilestl file="cube.stl"><drawscale x="1" y="1" z="1" /></drawfilestl>
    </mainlist></commands>
  </geometry>
  <floatings><floating mkbound="3" rhopbody="2000" /></floatings>
</casedef></case>
)";
    out.push_back(stl);
    return out;
}

// --- case.h5 ---
void run_case_h5(const std::uint8_t* data, std::size_t size) {
    const fs::path p = write_input("case.h5", data, size);
    expect_surge_errors_only("case_h5", [&] { read_case_file(p.string()); });
}

std::vector<fs::path> seed_case_h5(const fs::path& dir) {
    write_case_file((dir / "case.h5").string(), small_tank());
    return {dir / "case.h5"};
}

// --- part files (as the post tools read them) ---
void run_part_h5(const std::uint8_t* data, std::size_t size) {
    const fs::path p = write_input("part_0001.h5", data, size);
    expect_surge_errors_only("part_h5", [&] { post::read_part_file(p); });
}

std::vector<fs::path> seed_part_h5(const fs::path& dir) {
    const CaseModel m = small_tank();
    solver::Snapshot s;
    s.time = 0.005;
    s.id = m.particles.id;
    s.pos = m.particles.pos;
    s.vel = m.particles.vel;
    s.rho = m.particles.rho;
    s.press.assign(m.particles.size(), 12.5f);
    s.type = m.particles.type;
    s.mk = m.particles.mk;
    solver::PartInfo info;
    info.index = 1;
    info.dim = 2;
    info.case_name = m.name;
    solver::write_part_h5(dir / "part_0001.h5", s, info);
    return {dir / "part_0001.h5"};
}

// --- checkpoint: read into the real solver of the seed's case ---
void run_checkpoint_h5(const std::uint8_t* data, std::size_t size) {
    const fs::path p = write_input("checkpoint.h5", data, size);
    static const CaseModel m = small_tank();
    expect_surge_errors_only("checkpoint_h5", [&] {
        auto sim = solver::Simulation::create(m);
        solver::read_checkpoint(p, *sim);
    });
}

std::vector<fs::path> seed_checkpoint_h5(const fs::path& dir) {
    const fs::path c = dir / "tank";
    fs::create_directories(c);
    write_case_file((c / kCaseFileName).string(), small_tank());
    std::ostringstream console;
    solver::RunOptions o;
    o.casedir = c;
    o.threads = 1;
    o.vtk = false;
    o.console = &console;
    solver::run_case(o);
    fs::copy_file(c / "out" / solver::kCheckpointFileName, dir / "checkpoint.h5", fs::copy_options::overwrite_existing);
    fs::remove_all(c);
    return {dir / "checkpoint.h5"};
}
// --- the same readers behind a valid checksum ---
// A mutated file almost always fails the checksum, so HDF5 and the code reading its
// datasets would never see it: the sealed targets give the mutated body a fresh header.
template <void (*Read)(const std::uint8_t*, std::size_t)>
void run_sealed(const std::uint8_t* data, std::size_t size) {
    if (size <= h5::kHeaderBytes) return Read(data, size);
    std::string file(h5::kHeaderBytes, '\0');
    const std::string head = h5::checksum_header(data + h5::kHeaderBytes, size - h5::kHeaderBytes);
    file.replace(0, head.size(), head);
    file.append(reinterpret_cast<const char*>(data) + h5::kHeaderBytes, size - h5::kHeaderBytes);
    Read(reinterpret_cast<const std::uint8_t*>(file.data()), file.size());
}
}  // namespace

const std::vector<Target>& targets() {
    static const std::vector<Target> t = {
        {"xml", run_xml, seed_xml},
        {"case_h5", run_case_h5, seed_case_h5},
        {"part_h5", run_part_h5, seed_part_h5},
        {"checkpoint_h5", run_checkpoint_h5, seed_checkpoint_h5},
        {"case_h5_sealed", run_sealed<run_case_h5>, seed_case_h5},
        {"part_h5_sealed", run_sealed<run_part_h5>, seed_part_h5},
        {"checkpoint_h5_sealed", run_sealed<run_checkpoint_h5>, seed_checkpoint_h5},
    };
    return t;
}

const Target* find_target(const std::string& name) {
    for (const Target& t : targets())
        if (name == t.name) return &t;
    return nullptr;
}

void set_scratch_dir(const fs::path& dir) { g_scratch = dir; }

void limit_memory(std::size_t bytes) {
    struct rlimit rl {};
    rl.rlim_cur = rl.rlim_max = bytes;
    setrlimit(RLIMIT_AS, &rl);
}

}  // namespace surge::fuzz
