// How much memory this process may still take: what the kernel reports as available
// (MemAvailable), capped by the process's address-space limit (ulimit -v) and its cgroup's
// memory.max. Used to refuse a job that cannot fit before it runs for minutes and dies of
// std::bad_alloc.
#pragma once

#include <string>

namespace surge {

double available_memory_bytes();
std::string format_bytes(double bytes);   // "3.2 GiB", "850 MiB", "12 KiB"

}  // namespace surge
