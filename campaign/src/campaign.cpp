// The campaign driver: states, the table, results.csv, plots (docs/campaign.md).
#include "surge/campaign/case_runner.hpp"
#include "surge/campaign/engine.hpp"
#include "surge/campaign/subprocess.hpp"
#include "surge/core/errors.hpp"
#include "surge/core/staging.hpp"

#include <sched.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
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
    if (s == CaseState::Done && on_done_) on_done_();
}

void StatusBoard::print_table() const {
    std::printf("campaign: %-28s %-8s %s\n", "case", "state", "log");
    for (std::size_t i = 0; i < cases_.size(); ++i)
        std::printf("campaign: %-28s %-8s %s\n", cases_[i].spec.id.c_str(), state_name(cases_[i].state),
                    log_of(i).string().c_str());
    std::fflush(stdout);
}

std::string first_line(const fs::path& p) {
    std::ifstream in(p);
    std::string line;
    std::getline(in, line);
    return line;
}

std::vector<std::string> case_command(const CampaignOptions& o, const std::string& id) {
    std::vector<std::string> a{"campaign", o.study_file.string(), "--case", id, "-o", o.outdir.string()};
    if (!o.part.empty()) a.insert(a.end(), {"--part", o.part});
    return a;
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
    std::ostringstream out;
    out << "boulder,scale,xb0_over_xb,xb0 [m],displacement [m],displacement_over_S [m],mode,wall_time [s],"
           "final_speed [m/s],still_moving,run\n";
    int rows = 0;
    for (const CaseStatus& c : board.cases()) {
        if (c.spec.kind != CaseSpec::Kind::Boulder) continue;
        if (c.state != CaseState::Done && c.state != CaseState::Skipped) continue;
        const BoulderResult r = read_case_result(outdir / c.spec.id, c.spec.id);
        out << r.boulder << "," << format_number(r.scale) << "," << format_number(r.xb0_over_xb) << ","
            << format_number(r.xb0) << "," << format_number(r.displacement) << ","
            << format_number(r.displacement_over_s) << "," << r.mode << "," << format_number(r.wall_time) << ","
            << format_number(r.final_speed) << "," << (r.still_moving ? "yes" : "no") << "," << r.run << "\n";
        ++rows;
    }
    write_text_atomic(outdir / "results.csv", out.str());
    return rows;
}

int write_breaking(const fs::path& outdir, const StatusBoard& board) {
    std::ostringstream out;
    out << "scale,xb [m],xb_over_S [m],tb [s],tb_over_sqrtS [s],wall_time [s]\n";
    int rows = 0;
    for (const CaseStatus& c : board.cases()) {
        if (c.spec.kind != CaseSpec::Kind::Breaking) continue;
        if (c.state != CaseState::Done && c.state != CaseState::Skipped) continue;
        const BreakingResult b = read_breaking_result(outdir / c.spec.id);
        const double S = c.spec.scale;
        out << format_number(S) << "," << format_number(b.xb) << "," << format_number(b.xb / S) << ","
            << format_number(b.tb) << "," << format_number(b.tb / std::sqrt(S)) << "," << format_number(b.wall_time)
            << "\n";
        ++rows;
    }
    write_text_atomic(outdir / "breaking.csv", out.str());
    return rows;
}

namespace {

// A script of this tree's scripts/ (docs/plots.md) with /usr/bin/python3, when both exist; a
// failed plot or page is a warning, not a failed campaign.
void run_script(const char* name, std::vector<std::string> args) {
    const fs::path script = fs::path(SURGE_SCRIPTS_DIR) / name;
    const fs::path python = "/usr/bin/python3";
    if (!fs::exists(script) || !fs::exists(python)) {
        std::cout << "campaign: no " << name << " (" << (fs::exists(script) ? python : script).string() << " not found)\n";
        return;
    }
    args.insert(args.begin(), script.string());
    std::cout << "campaign: $ " << command_line(python, args) << std::endl;
    const int rc = run_and_wait(python, args);
    if (rc != 0) std::cerr << "campaign: warning: " << name << " exited with status " << rc << "\n";
}

}  // namespace

void recheck_boulders(const Study& s, const CampaignOptions& o, StatusBoard& board) {
    auto& cases = board.cases();
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const CaseSpec& c = cases[i].spec;
        // Every scale's: with place="similar" scale 1's breaking case places them all.
        if (cases[i].state != CaseState::Skipped || c.kind != CaseSpec::Kind::Boulder) continue;
        std::string why;
        if (!case_done(s, o.outdir, c, &why)) {
            std::cout << "campaign: " << c.id << " runs again: " << why << std::endl;
            board.set(i, CaseState::Pending);
        }
    }
}

namespace {

// Width twins (plan.hpp) the engine left (Slurm runs none) copy their original's result.
void resolve_twins(const Study& s, const CampaignOptions& o, StatusBoard& board) {
    auto& cases = board.cases();
    for (std::size_t i = 0; i < cases.size(); ++i) {
        if (cases[i].spec.twin_of.empty() || cases[i].state != CaseState::Pending) continue;
        const fs::path dir = o.outdir / cases[i].spec.id;
        fs::create_directories(dir);
        std::error_code ec;
        fs::remove(board.log_of(i), ec);
        int st = 0;
        waitpid(spawn_logged(self_exe(), case_command(o, cases[i].spec.id), board.log_of(i)), &st, 0);
        std::string why;
        if (exit_status(st) == 0 && case_done(s, o.outdir, cases[i].spec, &why)) {
            board.set(i, CaseState::Done);
        } else {
            const std::string note = first_line(dir / kFailed);
            board.set(i, CaseState::Failed, note.empty() ? "not run: " + why : note);
        }
    }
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

namespace {

// One part of a campaign (the study, or its convergence study) through its engine; the
// number of failed cases (-1 on a dry run).
long run_part(const Study& s, const CampaignOptions& o) {
    for (const std::string& w : s.warnings) std::cerr << w << "\n";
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
        return -1;
    }
    fs::create_directories(o.outdir);
    board.print_table();
    // The tables grow as cases finish (from those already done at the start), so a long
    // campaign shows what it has so far.
    const auto write_tables = [&] {
        try {
            write_results(o.outdir, board);
            write_breaking(o.outdir, board);
        } catch (const std::exception& e) {
            std::cerr << "campaign: warning: " << e.what() << "\n";
        }
    };
    write_tables();
    board.on_done(write_tables);
    if (o.engine == "local") {
        run_local(s, o, board);  // it checks skipped boulder cases again after a breaking case ran
    } else {
        run_slurm(s, o, board);
        // The boulder jobs were submitted before their breaking case ran again: one skipped
        // whose X_b has changed since holds results of another placement.
        if (std::any_of(board.cases().begin(), board.cases().end(), [](const CaseStatus& b) {
                return b.spec.kind == CaseSpec::Kind::Breaking && b.state == CaseState::Done;
            }))
            recheck_boulders(s, o, board);
        for (std::size_t i = 0; i < board.cases().size(); ++i)
            if (board.cases()[i].state == CaseState::Pending && board.cases()[i].spec.twin_of.empty())
                board.set(i, CaseState::Failed, "its breaking case changed after it was submitted: run the campaign again");
    }
    resolve_twins(s, o, board);
    board.print_table();

    const int rows = write_results(o.outdir, board);
    std::cout << "campaign: " << rows << " rows written to " << (o.outdir / "results.csv").string() << std::endl;
    const int breaking_rows = write_breaking(o.outdir, board);
    std::cout << "campaign: " << breaking_rows << " rows written to " << (o.outdir / "breaking.csv").string() << std::endl;
    if (rows > 0 && o.plot)
        run_script("plot_displacement.py", {(o.outdir / "results.csv").string(), "-o", (o.outdir / "displacement").string()});
    const std::size_t failed = board.count(CaseState::Failed);
    if (failed > 0) std::cerr << "campaign: " << failed << " of " << board.cases().size() << " cases failed:\n";
    for (std::size_t i = 0; i < board.cases().size(); ++i) {
        const CaseStatus& c = board.cases()[i];
        if (c.state != CaseState::Failed) continue;
        std::cerr << "campaign:   " << c.spec.id << ": " << c.note;
        if (fs::exists(board.log_of(i))) std::cerr << " (log: " << board.log_of(i).string() << ")";
        std::cerr << "\n";
    }
    return static_cast<long>(failed);
}

}  // namespace

int run_campaign(const Study& s, const CampaignOptions& o) {
    if (o.engine != "local" && o.engine != "slurm")
        throw InputError("--engine", 0, "", "expected local or slurm, got " + o.engine);
    long failed = run_part(s, o);
    CampaignOptions sub = o;
    sub.outdir = o.outdir / kConvergencePart;
    sub.part = kConvergencePart;
    if (s.convergence) failed = std::max(failed, 0L) + std::max(run_part(*s.convergence, sub), 0L);
    if (o.dry_run) return 0;
    if (o.plot && fs::exists(o.outdir / "results.csv")) {
        const fs::path page = s.report_page.empty() ? o.outdir / "study.md" : s.report_page;
        std::vector<std::string> args{o.outdir.string(), "--study", s.file.string(), "-o", page.string()};
        if (s.convergence && fs::exists(sub.outdir / "results.csv")) {
            args.push_back("--convergence");
            args.push_back(sub.outdir.string());
        }
        run_script("study_report.py", args);
    }
    return failed == 0 ? 0 : 1;
}

}  // namespace surge::campaign
