// The campaign runs the other surge tools as subprocesses of the same executable, so that
// every case is also a plain shell command (for Slurm).
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace surge::campaign {

// This executable (/proc/self/exe): runs `surge campaign ... --case ID`.
std::filesystem::path self_exe();
// The executable of the tools (scale, gencase, run, post): $SURGE_EXE when set (tests put a
// fake there), else self_exe().
std::filesystem::path tool_exe();

// Runs `exe args...`, inheriting stdout/stderr, and waits; returns its exit status
// (128 + signal when killed). Throws RunError when it cannot start.
int run_and_wait(const std::filesystem::path& exe, const std::vector<std::string>& args);

// Starts `exe args...` with stdout and stderr appended to log; returns the pid.
pid_t spawn_logged(const std::filesystem::path& exe, const std::vector<std::string>& args,
                   const std::filesystem::path& log);

// Exit status of a waitpid status word (128 + signal when killed).
int exit_status(int wait_status);

// Shell-quoted command line, for logs and job scripts.
std::string shell_quote(const std::string& s);
std::string command_line(const std::filesystem::path& exe, const std::vector<std::string>& args);

}  // namespace surge::campaign
