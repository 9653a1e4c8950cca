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
    saved_ = install_stop_handlers(on_stop_signal);
}

StopSignals::~StopSignals() { restore_stop_handlers(saved_); }

bool StopSignals::requested() const { return g_stop_signal.load() != 0; }
int StopSignals::signal_number() const { return g_stop_signal.load(); }
void StopSignals::request(int signum) { g_stop_signal.store(signum); }

}  // namespace surge::solver
