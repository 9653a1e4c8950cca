// Running every case of a campaign: on this machine (a process pool) or through Slurm
// (job arrays with dependencies), then results.csv and the plots (docs/campaign.md).
#pragma once

#include "surge/campaign/plan.hpp"
#include "surge/campaign/study.hpp"

#include <filesystem>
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
};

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
    // Sets a case's state; prints one line when it changed.
    void set(std::size_t i, CaseState s, const std::string& note = "");
    void print_table() const;
    std::filesystem::path log_of(std::size_t i) const;
    std::size_t count(CaseState s) const;

private:
    std::filesystem::path outdir_;
    std::vector<CaseStatus> cases_;
};

// The whole campaign; returns the exit status (1 when a case failed).
int run_campaign(const Study& s, const CampaignOptions& o);

// Engines: bring every Pending case of the board to Done or Failed.
void run_local(const Study& s, const CampaignOptions& o, StatusBoard& board);
void run_slurm(const Study& s, const CampaignOptions& o, StatusBoard& board);

// Threads per case of the local engine: max(1, cores / jobs), and no more than the study's
// threads when it gives them (OpenMP threads spin when cores are oversubscribed).
int local_threads(const Study& s, int jobs);
int available_cores();

// DIR/results.csv from the boulder cases done; returns the rows written.
int write_results(const std::filesystem::path& outdir, const StatusBoard& board);

}  // namespace surge::campaign
