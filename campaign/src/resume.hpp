// A case interrupted (the machine went down, Slurm's time limit, Ctrl-C, a full disk) goes on
// from its run's last checkpoint when the campaign runs it again, instead of starting over
// (docs/campaign.md, "A case interrupted"). Before each `surge run` the case writes RESUME:
// the case's fingerprint, settle_tmax and the time that run goes to. A later attempt for the
// same case, with the same case.xml, gencase's case.h5 and the run's checkpoint in place runs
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

// RESUME as written: the case's fingerprint, the study's settle_tmax (left out of the
// fingerprint; it decides how far a boulder still moving runs on after the first run) and
// where the run was going.
struct NotedRun {
    std::string fingerprint;
    std::optional<double> settle_tmax;  // absent in the markers of 6578b71
    RunTarget target;
};

// Written (atomically) just before a run step of the case in dir.
void note_run(const std::filesystem::path& dir, const NotedRun& run);

// dir's RESUME, if there and readable (whether or not it still applies).
std::optional<NotedRun> noted_run(const std::filesystem::path& dir);

// The run to continue, if dir holds an interrupted one of this case: RESUME with this
// fingerprint, and either the same first run (first.target) or the same settle_tmax; case.xml
// equal to case_xml; case/case.h5 and case/out/checkpoint.h5. first: the case now, its first run.
std::optional<RunTarget> interrupted_run(const std::filesystem::path& dir, const NotedRun& first,
                                         const std::string& case_xml);

// The case ended (done, or failed in a way another attempt should start afresh from).
void forget_run(const std::filesystem::path& dir);

// An exit status after which the run's checkpoint is the one to go on from: stopped by a
// signal that asks a process to stop (SIGHUP, SIGINT, SIGKILL, SIGTERM, SIGXCPU: a user, a
// batch system's time limit, a machine going down), an output that could not be written
// (disk full) or a busy case folder. A crash (SIGSEGV, SIGABRT, ...) is a failure.
bool run_can_go_on(int exit_status);

}  // namespace surge::campaign
