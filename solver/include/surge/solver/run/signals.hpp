// SIGINT / SIGTERM as a polite stop request: the handler only sets an atomic flag,
// the run loop polls it after each step, then checkpoints and exits.
#pragma once

#include "surge/core/interrupt.hpp"   // signal_name, the handlers' install and restore

namespace surge::solver {

// Installs the handlers for its lifetime and restores the previous ones after.
// One at a time (the flag is process-wide, as signals are).
class StopSignals {
public:
    StopSignals();
    ~StopSignals();
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

    bool requested() const;
    int signal_number() const;   // the signal that asked, 0 when none
    // For tests and for callers that want to stop the loop without a signal.
    static void request(int signum);

private:
    SavedStopHandlers saved_;
};

}  // namespace surge::solver
