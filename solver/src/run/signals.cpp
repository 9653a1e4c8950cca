#include "surge/solver/run/signals.hpp"

#include <atomic>

namespace surge::solver {
namespace {
// Lock-free, so it is safe to store from a signal handler (the handler does nothing else).
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "signal flag must be lock-free");

extern "C" void on_stop_signal(int signum) { g_stop_signal.store(signum); }
}  // namespace

StopSignals::StopSignals() {
    g_stop_signal.store(0);
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;  // a signal during a file write must not fail the write
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
}

StopSignals::~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
}

bool StopSignals::requested() const { return g_stop_signal.load() != 0; }
int StopSignals::signal_number() const { return g_stop_signal.load(); }
void StopSignals::request(int signum) { g_stop_signal.store(signum); }

const char* signal_name(int signum) {
    switch (signum) {
        case SIGINT: return "SIGINT";
        case SIGTERM: return "SIGTERM";
        default: return "signal";
    }
}

}  // namespace surge::solver
