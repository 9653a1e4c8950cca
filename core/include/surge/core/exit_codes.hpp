// The exit status of every surge command (docs/running.md#exit-status).
#pragma once

#include <exception>

namespace surge::exit_code {

inline constexpr int kOk = 0;
inline constexpr int kError = 1;    // bad input, a blow-up, any other failure
inline constexpr int kUsage = 2;    // the command line itself is wrong
inline constexpr int kOutput = 3;   // an output could not be written (disk full, I/O error)
inline constexpr int kBusy = 4;     // the case folder is in use by another surge process
// 128 + N: stopped by signal N (130 SIGINT, 143 SIGTERM), what was written kept.

// The status for an error that ended a command (OutputError, BusyError, InterruptedError
// have their own; anything else is kError).
int of(const std::exception& e);

}  // namespace surge::exit_code
