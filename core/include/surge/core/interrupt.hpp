// SIGINT / SIGTERM for tools that write an output at the end (gencase): while nothing is
// on disk the process ends at once (status 128 + signal); while an output is being
// written (a Critical section) the signal is held back, and check() turns it into an
// InterruptedError, so that the writer's own cleanup (StagingDir removes its temporary
// folder) runs and nothing half-written stays behind. SIGKILL cannot be caught: a
// temporary folder may then remain (docs/running.md).
#pragma once

namespace surge {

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
