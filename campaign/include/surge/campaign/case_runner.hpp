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

// Simulated time of a case's run at its scale (< 0: the case's TimeMax): t1 sqrt(S), Froude
// similarity (time scales with the square root of length).
double case_tmax(const Study& s, const CaseSpec& c);

// A boulder case's row of results.csv (DIR/<id>/result.json).
struct BoulderResult {
    std::string boulder, mode;
    double scale = 1, xb0_over_xb = 0, xb0 = 0, displacement = 0, displacement_over_s = 0, wall_time = 0;
};
BoulderResult read_result(const std::filesystem::path& json);

}  // namespace surge::campaign
