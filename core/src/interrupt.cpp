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
struct sigaction g_old_int {}, g_old_term {};
static_assert(std::atomic<int>::is_always_lock_free, "signal flags must be lock-free");

const char* name_of(int sig) { return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : "a signal"; }

// Only async-signal-safe calls: atomics, write(2), _exit(2).
extern "C" void on_signal(int sig) {
    if (g_critical.load() > 0) {
        g_pending.store(sig);
        return;
    }
    const char* n = name_of(sig);
    const char a[] = "surge: interrupted by ", b[] = " (nothing was written)\n";
    [[maybe_unused]] ssize_t w = ::write(2, a, sizeof a - 1);
    w = ::write(2, n, std::strlen(n));
    w = ::write(2, b, sizeof b - 1);
    _exit(128 + sig);
}
}  // namespace

InterruptGuard::InterruptGuard() {
    g_pending.store(0);
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    sigaction(SIGINT, &sa, &g_old_int);
    sigaction(SIGTERM, &sa, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
    sigaction(SIGINT, &g_old_int, nullptr);
    sigaction(SIGTERM, &g_old_term, nullptr);
}

InterruptGuard::Critical::Critical() { g_critical.fetch_add(1); }
InterruptGuard::Critical::~Critical() { g_critical.fetch_sub(1); }

void InterruptGuard::check(const char* left) {
    const int sig = g_pending.exchange(0);
    if (sig) throw InterruptedError(std::string("interrupted by ") + name_of(sig) + "; " + left, sig);
}

}  // namespace surge
