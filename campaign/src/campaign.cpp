// The campaign driver: states, the table, results.csv, plots (docs/campaign.md).
#include "surge/campaign/case_runner.hpp"
#include "surge/campaign/engine.hpp"
#include "surge/campaign/subprocess.hpp"
#include "surge/core/errors.hpp"

#include <sched.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <thread>

namespace surge::campaign {
namespace fs = std::filesystem;

const char* state_name(CaseState s) {
    switch (s) {
        case CaseState::Pending: return "pending";
        case CaseState::Running: return "running";
        case CaseState::Done: return "done";
        case CaseState::Failed: return "failed";
        case CaseState::Skipped: return "skipped";
    }
    return "?";
}

StatusBoard::StatusBoard(const fs::path& outdir, std::vector<CaseStatus> cases)
    : outdir_(outdir), cases_(std::move(cases)) {}

fs::path StatusBoard::log_of(std::size_t i) const { return outdir_ / cases_[i].spec.id / kLog; }

std::size_t StatusBoard::count(CaseState s) const {
    std::size_t n = 0;
    for (const CaseStatus& c : cases_) n += c.state == s;
    return n;
}

void StatusBoard::set(std::size_t i, CaseState s, const std::string& note) {
    CaseStatus& c = cases_[i];
    if (c.state == s && c.note == note) return;
    c.state = s;
    c.note = note;
    std::printf("campaign: %-28s %-8s [done %zu, running %zu, pending %zu, failed %zu, skipped %zu]%s%s\n",
                c.spec.id.c_str(), state_name(s), count(CaseState::Done), count(CaseState::Running),
                count(CaseState::Pending), count(CaseState::Failed), count(CaseState::Skipped),
                note.empty() ? "" : "  ", note.c_str());
    std::fflush(stdout);
}

void StatusBoard::print_table() const {
    std::printf("campaign: %-28s %-8s %s\n", "case", "state", "log");
    for (std::size_t i = 0; i < cases_.size(); ++i)
        std::printf("campaign: %-28s %-8s %s\n", cases_[i].spec.id.c_str(), state_name(cases_[i].state),
                    log_of(i).string().c_str());
    std::fflush(stdout);
}

int available_cores() {
    cpu_set_t set;
    if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
    return std::max(1u, std::thread::hardware_concurrency());
}

int local_threads(const Study& s, int jobs) {
    int t = std::max(1, available_cores() / std::max(1, jobs));
    if (s.threads > 0) t = std::min(t, s.threads);
    return t;
}

int write_results(const fs::path& outdir, const StatusBoard& board) {
    const fs::path path = outdir / "results.csv";
    std::ofstream out(path);
    if (!out) throw RunError(path.string() + ": cannot write");
    out << "boulder,scale,xb0_over_xb,xb0 [m],displacement [m],displacement_over_S [m],mode,wall_time [s]\n";
    int rows = 0;
    for (const CaseStatus& c : board.cases()) {
        if (c.spec.kind != CaseSpec::Kind::Boulder) continue;
        if (c.state != CaseState::Done && c.state != CaseState::Skipped) continue;
        const BoulderResult r = read_result(outdir / c.spec.id / "result.json");
        out << r.boulder << "," << format_number(r.scale) << "," << format_number(r.xb0_over_xb) << ","
            << format_number(r.xb0) << "," << format_number(r.displacement) << ","
            << format_number(r.displacement_over_s) << "," << r.mode << "," << format_number(r.wall_time) << "\n";
        ++rows;
    }
    if (!out.flush()) throw RunError(path.string() + ": cannot write");
    return rows;
}

namespace {

// scripts/plot_displacement.py (docs/plots.md), when this tree has it; a failed plot is a
// warning, not a failed campaign.
void plot_results(const fs::path& outdir) {
    const fs::path script = fs::path(SURGE_SCRIPTS_DIR) / "plot_displacement.py";
    const fs::path python = "/usr/bin/python3";
    if (!fs::exists(script) || !fs::exists(python)) {
        std::cout << "campaign: no plots (" << (fs::exists(script) ? python : script).string() << " not found)\n";
        return;
    }
    const std::vector<std::string> args{script.string(), (outdir / "results.csv").string(), "-o",
                                        (outdir / "displacement").string()};
    std::cout << "campaign: $ " << command_line(python, args) << std::endl;
    const int rc = run_and_wait(python, args);
    if (rc != 0) std::cerr << "campaign: warning: plot_displacement.py exited with status " << rc << "\n";
}

void dry_run_report(const Study& s, const CampaignOptions& o, const StatusBoard& board) {
    const int threads = o.engine == "local" ? local_threads(s, o.jobs) : std::max(1, s.threads);
    for (const CaseStatus& c : board.cases()) {
        std::cout << "campaign: " << c.spec.id << " (" << state_name(c.state) << ")\n";
        if (c.state == CaseState::Skipped) continue;
        for (const std::string& line : describe_case(s, o.outdir, c.spec, threads)) std::cout << "    " << line << "\n";
    }
}

}  // namespace

int run_campaign(const Study& s, const CampaignOptions& o) {
    for (const std::string& w : s.warnings) std::cerr << w << "\n";
    if (o.engine != "local" && o.engine != "slurm")
        throw InputError("--engine", 0, "", "expected local or slurm, got " + o.engine);
    std::vector<CaseStatus> cases;
    for (const CaseSpec& c : plan_cases(s)) {
        CaseStatus st;
        st.spec = c;
        st.state = case_done(s, o.outdir, c) ? CaseState::Skipped : CaseState::Pending;
        cases.push_back(st);
    }
    StatusBoard board(o.outdir, std::move(cases));
    std::cout << "campaign: study " << s.name << ": " << board.cases().size() << " cases ("
              << board.count(CaseState::Skipped) << " already done), engine " << o.engine << ", folder "
              << o.outdir.string() << std::endl;
    if (o.dry_run) {
        dry_run_report(s, o, board);
        if (o.engine == "slurm") run_slurm(s, o, board);  // writes the job scripts, submits nothing
        return 0;
    }
    fs::create_directories(o.outdir);
    board.print_table();
    if (o.engine == "local") run_local(s, o, board);
    else run_slurm(s, o, board);
    board.print_table();

    const int rows = write_results(o.outdir, board);
    std::cout << "campaign: " << rows << " rows written to " << (o.outdir / "results.csv").string() << std::endl;
    if (rows > 0 && o.plot) plot_results(o.outdir);
    const std::size_t failed = board.count(CaseState::Failed);
    if (failed == 0) return 0;
    std::cerr << "campaign: " << failed << " of " << board.cases().size() << " cases failed:\n";
    for (std::size_t i = 0; i < board.cases().size(); ++i) {
        const CaseStatus& c = board.cases()[i];
        if (c.state != CaseState::Failed) continue;
        std::cerr << "campaign:   " << c.spec.id << ": " << c.note;
        if (fs::exists(board.log_of(i))) std::cerr << " (log: " << board.log_of(i).string() << ")";
        std::cerr << "\n";
    }
    return 1;
}

}  // namespace surge::campaign
