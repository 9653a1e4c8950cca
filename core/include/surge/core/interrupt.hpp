// SIGINT / SIGTERM for tools that write an output at the end (gencase): while nothing is
// on disk the process ends at once (status 128 + signal); while an output is being
// written (a Critical section) the signal is held back, and check() turns it into an
// InterruptedError, so that the writer's own cleanup (StagingDir removes its temporary
// folder) runs and nothing half-written stays behind. SIGKILL cannot be caught: a
// temporary folder may then remain (docs/running.md).
#pragma once

#include <csignal>

namespace surge {

// "SIGINT", "SIGTERM" or "signal".
const char* signal_name(int signum);

// SIGINT and SIGTERM sent to `handler` (SA_RESTART: a signal during a file write must not
// fail the write) until restore_stop_handlers() puts the previous ones back. Shared by the
// guard below and the run loop's StopSignals (solver/signals.hpp).
struct SavedStopHandlers {
    struct sigaction on_int {};
    struct sigaction on_term {};
};
SavedStopHandlers install_stop_handlers(void (*handler)(int));
void restore_stop_handlers(const SavedStopHandlers& saved);

class InterruptGuard {
public:
    InterruptGuard();    // installs the handlers (one guard at a time)
    ~InterruptGuard();   // restores the previous ones
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

    // While one is alive a signal is only recorded (no effect without a guard).
    class Critical {
    public:
        Critical();
        ~Critical();
        Critical(const Critical&) = delete;
        Critical& operator=(const Critical&) = delete;
    };

    // InterruptedError ("interrupted by SIGTERM; <left>") when a signal was held back.
    static void check(const char* left);
};

}  // namespace surge
