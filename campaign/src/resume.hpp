// A case interrupted (the machine went down, Slurm's time limit, Ctrl-C, a full disk) goes on
// from its run's last checkpoint when the campaign runs it again, instead of starting over
// (docs/campaign.md, "A case interrupted"). Before each `surge run` the case writes RESUME:
// its fingerprint and the time that run goes to. A later attempt with the same fingerprint,
// the same case.xml, gencase's case.h5 and the run's checkpoint in place runs
// `surge run --restart` to that time, which gives what one run through would have given
// bit for bit (the solver's restart tests), and carries on as the first attempt would have.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace surge::campaign {

inline constexpr const char* kResume = "RESUME";

// Where an interrupted run was going: tmax as passed to `surge run` (none: the case's own TimeMax).
struct RunTarget {
    std::optional<double> tmax;
};

// Written (atomically) just before a run step of the case in dir.
void note_run_target(const std::filesystem::path& dir, const std::string& fingerprint, const RunTarget& t);

// The run to continue, if dir holds an interrupted one of this case: RESUME for this
// fingerprint, case.xml equal to case_xml, case/case.h5 and case/out/checkpoint.h5.
std::optional<RunTarget> interrupted_run(const std::filesystem::path& dir, const std::string& fingerprint,
                                         const std::string& case_xml);

// The case ended (done, or failed in a way another attempt should start afresh from).
void forget_run(const std::filesystem::path& dir);

// An exit status of `surge run` after which its checkpoint is the one to go on from:
// interrupted by a signal (128 + n) or an output that could not be written (disk full).
bool run_can_go_on(int exit_status);

}  // namespace surge::campaign
