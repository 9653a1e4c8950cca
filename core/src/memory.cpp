#include "surge/core/memory.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace surge {
namespace {
// A value from a "Key: N kB" file such as /proc/meminfo or /proc/self/status.
double kib_field(const char* file, const std::string& key) {
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line))
        if (line.rfind(key + ":", 0) == 0) {
            std::istringstream s(line.substr(key.size() + 1));
            double v = -1;
            s >> v;
            return v >= 0 ? v * 1024 : -1;
        }
    return -1;
}

double number_in(const char* file) {
    std::ifstream in(file);
    double v = -1;
    if (in >> v) return v;
    return -1;   // missing, or "max"
}
}  // namespace

double available_memory_bytes() {
    double avail = kib_field("/proc/meminfo", "MemAvailable");
    if (avail < 0) avail = std::numeric_limits<double>::infinity();
    struct rlimit rl {};
    if (getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY) {
        const double used = std::max(0.0, kib_field("/proc/self/status", "VmSize"));
        avail = std::min(avail, static_cast<double>(rl.rlim_cur) - used);
    }
    const double max = number_in("/sys/fs/cgroup/memory.max"), cur = number_in("/sys/fs/cgroup/memory.current");
    if (max > 0 && cur >= 0) avail = std::min(avail, max - cur);
    return std::max(0.0, avail);
}

std::string format_bytes(double b) {
    char buf[32];
    if (b >= 1024.0 * 1024 * 1024) std::snprintf(buf, sizeof buf, "%.1f GiB", b / (1024.0 * 1024 * 1024));
    else if (b >= 1024.0 * 1024) std::snprintf(buf, sizeof buf, "%.0f MiB", b / (1024.0 * 1024));
    else std::snprintf(buf, sizeof buf, "%.0f KiB", b / 1024.0);
    return buf;
}

}  // namespace surge
