// One case of a campaign, start to finish (the hidden `surge campaign STUDY --case ID`, which
// both engines run): make its XML, gencase, run, post, check, write DONE last.
#pragma once

#include "surge/campaign/plan.hpp"
#include "surge/campaign/study.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace surge::campaign {

// Runs the case; prints its steps to stdout (the case log). 0 when done, 1 when it failed
// (FAILED then holds the one-line reason).
int run_case(const Study& s, const std::filesystem::path& outdir, const CaseSpec& c, int threads);

// Finished and still valid: DONE written for the same inputs (fingerprint), run_summary.json
// "finished" and the post outputs there. why (if given) says what is missing otherwise.
bool case_done(const Study& s, const std::filesystem::path& outdir, const CaseSpec& c,
               std::string* why = nullptr);

// What the case's result depends on (study entries, base case contents), hashed; boulder
// cases include their breaking case's.
std::string case_fingerprint(const Study& s, const CaseSpec& c);

// The steps the case would run, as shell-like lines (for --dry-run).
std::vector<std::string> describe_case(const Study& s, const std::filesystem::path& outdir,
                                       const CaseSpec& c, int threads);

// The cases that must be done before this one starts: a boulder case's breaking case (and
// scale 1's with place="similar"), a width twin's original.
std::vector<std::string> case_prerequisites(const Study& s, const CaseSpec& c);

// Simulated time of a case's run at its scale (< 0: the case's TimeMax): t1 sqrt(S), Froude
// similarity (time scales with the square root of length).
double case_tmax(const Study& s, const CaseSpec& c);

// A boulder case's row of results.csv: DIR/<id>/result.json, and from its
// floating_summary.csv the body's speed at the end and whether it was still moving.
struct BoulderResult {
    std::string boulder, mode;
    double scale = 1, xb0_over_xb = 0, xb0 = 0, displacement = 0, displacement_over_s = 0, wall_time = 0;
    double final_speed = 0;
    bool still_moving = false;
    std::string run;  // the case whose run gave the row: its own id, or a width twin's original
};
BoulderResult read_result(const std::filesystem::path& json);
BoulderResult read_case_result(const std::filesystem::path& case_dir, const std::string& id);

// A breaking case's X_b and t_b (breaking.json) and its run's wall time.
struct BreakingResult {
    double xb = 0, tb = 0, wall_time = 0;
};
BreakingResult read_breaking_result(const std::filesystem::path& case_dir);

// The one body of a case's floating_summary.csv (surge post floating); RunError when it is
// not exactly one well-formed row.
struct FloatingRow {
    double dx = 0, final_speed = 0;
    std::string mode;
    bool still_moving = false;
};
FloatingRow read_floating_row(const std::filesystem::path& csv);

}  // namespace surge::campaign
