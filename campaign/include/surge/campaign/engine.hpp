// Running every case of a campaign: on this machine (a process pool) or through Slurm
// (job arrays with dependencies), then results.csv and the plots (docs/campaign.md).
#pragma once

#include "surge/campaign/plan.hpp"
#include "surge/campaign/study.hpp"

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace surge::campaign {

struct CampaignOptions {
    std::filesystem::path study_file;  // absolute
    std::filesystem::path outdir;      // absolute
    std::string engine = "local";      // local | slurm
    int jobs = 0;                      // local: processes at once (0: 1); slurm: array throttle (0: none)
    bool dry_run = false;
    bool plot = true;
    std::string part;                  // "" or kConvergencePart: the part of the study it runs
    std::vector<std::string> sbatch;   // slurm: extra sbatch arguments (--time, --partition, ...)
};

// The first line of a file (a FAILED marker's reason); empty when it is absent.
std::string first_line(const std::filesystem::path& p);

// The hidden per-case command of a case: `campaign STUDY --case ID -o DIR [--part P]`.
std::vector<std::string> case_command(const CampaignOptions& o, const std::string& id);

enum class CaseState { Pending, Running, Done, Failed, Skipped };
const char* state_name(CaseState s);

struct CaseStatus {
    CaseSpec spec;
    CaseState state = CaseState::Pending;
    std::string note;  // why it failed
};

// The campaign's case list with its states, printed as it changes.
class StatusBoard {
public:
    StatusBoard(const std::filesystem::path& outdir, std::vector<CaseStatus> cases);
    std::vector<CaseStatus>& cases() { return cases_; }
    const std::vector<CaseStatus>& cases() const { return cases_; }
    // Sets a case's state; prints one line when it changed, and calls the done hook when a
    // case became Done.
    void set(std::size_t i, CaseState s, const std::string& note = "");
    // Called after each case that becomes Done (the campaign rewrites results.csv there).
    void on_done(std::function<void()> hook) { on_done_ = std::move(hook); }
    void print_table() const;
    std::filesystem::path log_of(std::size_t i) const;
    std::size_t count(CaseState s) const;

private:
    std::filesystem::path outdir_;
    std::vector<CaseStatus> cases_;
    std::function<void()> on_done_;
};

// The whole campaign; returns the exit status (1 when a case failed).
int run_campaign(const Study& s, const CampaignOptions& o);

// Engines: bring every Pending case of the board to Done or Failed, except the width twins
// (CaseSpec::twin_of), which run_campaign settles afterwards.
void run_local(const Study& s, const CampaignOptions& o, StatusBoard& board);
void run_slurm(const Study& s, const CampaignOptions& o, StatusBoard& board);

// After a breaking case ran: the boulder cases skipped at the start are checked again (their
// X_b may have changed) and become Pending when they no longer hold.
void recheck_boulders(const Study& s, const CampaignOptions& o, StatusBoard& board);

// Threads per case of the local engine: max(1, cores / jobs), and no more than the study's
// threads when it gives them (OpenMP threads spin when cores are oversubscribed).
int local_threads(const Study& s, int jobs);
int available_cores();

// DIR/results.csv from the boulder cases done; returns the rows written.
int write_results(const std::filesystem::path& outdir, const StatusBoard& board);
// DIR/breaking.csv, X_b and t_b per scale from the breaking cases done; returns the rows.
int write_breaking(const std::filesystem::path& outdir, const StatusBoard& board);

}  // namespace surge::campaign
