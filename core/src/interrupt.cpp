#include "surge/core/interrupt.hpp"

#include "surge/core/errors.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <string>

namespace surge {
namespace {
std::atomic<int> g_critical{0};
std::atomic<int> g_pending{0};
SavedStopHandlers g_saved;
static_assert(std::atomic<int>::is_always_lock_free, "signal flags must be lock-free");

// Only async-signal-safe calls: atomics, write(2), _exit(2).
extern "C" void on_signal(int sig) {
    if (g_critical.load() > 0) {
        g_pending.store(sig);
        return;
    }
    const char* n = signal_name(sig);
    const char a[] = "surge: interrupted by ", b[] = " (nothing was written)\n";
    [[maybe_unused]] ssize_t w = ::write(2, a, sizeof a - 1);
    w = ::write(2, n, std::strlen(n));
    w = ::write(2, b, sizeof b - 1);
    _exit(128 + sig);
}
}  // namespace

const char* signal_name(int signum) {
    switch (signum) {
        case SIGINT: return "SIGINT";
        case SIGTERM: return "SIGTERM";
        default: return "signal";
    }
}

SavedStopHandlers install_stop_handlers(void (*handler)(int)) {
    SavedStopHandlers saved;
    struct sigaction sa {};
    sa.sa_handler = handler;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    sigaction(SIGINT, &sa, &saved.on_int);
    sigaction(SIGTERM, &sa, &saved.on_term);
    return saved;
}

void restore_stop_handlers(const SavedStopHandlers& saved) {
    sigaction(SIGINT, &saved.on_int, nullptr);
    sigaction(SIGTERM, &saved.on_term, nullptr);
}

InterruptGuard::InterruptGuard() {
    g_pending.store(0);
    g_saved = install_stop_handlers(on_signal);
}

InterruptGuard::~InterruptGuard() { restore_stop_handlers(g_saved); }

InterruptGuard::Critical::Critical() { g_critical.fetch_add(1); }
InterruptGuard::Critical::~Critical() { g_critical.fetch_sub(1); }

void InterruptGuard::check(const char* left) {
    const int sig = g_pending.exchange(0);
    if (sig) throw InterruptedError(std::string("interrupted by ") + signal_name(sig) + "; " + left, sig);
}

}  // namespace surge
