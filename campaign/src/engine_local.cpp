// --engine local: a pool of `surge campaign STUDY --case ID` processes on this machine.
// Breaking cases first; a scale's boulder cases once its breaking case is done (they read
// its breaking.json); a failed breaking case fails its boulder cases without running them.
#include "surge/campaign/case_runner.hpp"
#include "surge/campaign/engine.hpp"
#include "surge/campaign/subprocess.hpp"
#include "surge/core/errors.hpp"

#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <map>
#include <sstream>
#include <vector>

namespace surge::campaign {
namespace fs = std::filesystem;

namespace {

std::size_t index_of(const StatusBoard& board, const std::string& id) {
    for (std::size_t i = 0; i < board.cases().size(); ++i)
        if (board.cases()[i].spec.id == id) return i;
    throw RunError("campaign: no case " + id);
}

}  // namespace

void run_local(const Study& s, const CampaignOptions& o, StatusBoard& board) {
    const int jobs = std::max(1, o.jobs);
    const int threads = local_threads(s, jobs);
    std::cout << "campaign: local engine, " << jobs << " case(s) at once, " << threads << " thread(s) each, "
              << local_threads(s, 1) << " for a case alone (" << available_cores() << " cores)" << std::endl;
    const fs::path self = self_exe();
    std::map<pid_t, std::size_t> running;
    auto& cases = board.cases();
    for (;;) {
        // What is ready, in plan order (breaking cases come first): a boulder case after its
        // breaking case(s); a width twin (a copy, milliseconds) after its original, so that
        // its rows are in the tables as soon as the original's.
        std::vector<std::size_t> ready;
        for (std::size_t i = 0; i < cases.size(); ++i) {
            if (cases[i].state != CaseState::Pending) continue;
            const CaseSpec& c = cases[i].spec;
            bool all_done = true, failed = false;
            for (const std::string& id : case_prerequisites(s, c)) {
                const CaseStatus& b = cases[index_of(board, id)];
                if (b.state == CaseState::Failed) {
                    board.set(i, CaseState::Failed,
                              std::string("not run: its ") + (c.twin_of.empty() ? "breaking case " : "width twin ") +
                                  id + " failed");
                    failed = true;
                    break;
                }
                all_done = all_done && (b.state == CaseState::Done || b.state == CaseState::Skipped);
            }
            if (!failed && all_done) ready.push_back(i);
        }
        for (std::size_t k = 0; k < ready.size() && static_cast<int>(running.size()) < jobs; ++k) {
            const std::size_t i = ready[k];
            const CaseSpec& c = cases[i].spec;
            // A case alone (nothing running, nothing else ready: a breaking case the others
            // wait for) gets every core; nothing can start beside it before it ends, and the
            // results do not depend on the thread count.
            const int t = running.empty() && ready.size() == 1 ? local_threads(s, 1) : threads;
            const fs::path dir = o.outdir / c.id;
            fs::create_directories(dir);
            std::error_code ec;
            for (const char* stale : {kLog, kRunning, kFailed}) fs::remove(dir / stale, ec);
            std::vector<std::string> args = case_command(o, c.id);
            args.insert(args.end(), {"--threads", std::to_string(t)});
            running[spawn_logged(self, args, board.log_of(i))] = i;
            board.set(i, CaseState::Running);
        }
        if (running.empty()) break;
        int st = 0;
        const pid_t pid = waitpid(-1, &st, 0);
        if (pid < 0) {
            if (errno == EINTR) continue;
            throw RunError(std::string("campaign: waitpid failed: ") + std::strerror(errno));
        }
        const auto it = running.find(pid);
        if (it == running.end()) continue;  // not one of ours (the plot, say)
        const std::size_t i = it->second;
        running.erase(it);
        std::string why;
        if (exit_status(st) == 0 && case_done(s, o.outdir, cases[i].spec, &why)) {
            board.set(i, CaseState::Done);
            if (cases[i].spec.kind == CaseSpec::Kind::Breaking) recheck_boulders(s, o, board);
        } else {
            std::string note = first_line(o.outdir / cases[i].spec.id / kFailed);
            if (note.empty())
                note = exit_status(st) == 0 ? "ended without a valid result: " + why
                                            : "exited with status " + std::to_string(exit_status(st));
            board.set(i, CaseState::Failed, note);
        }
    }
    // Whatever is still pending could never start (its breaking case failed).
    for (std::size_t i = 0; i < cases.size(); ++i)
        if (cases[i].state == CaseState::Pending) board.set(i, CaseState::Failed, "not run");
}

}  // namespace surge::campaign
