// Wall-clock time stamps for logs and markers (never inside part files, which must stay
// byte-identical between runs).
#pragma once

#include <string>

namespace surge {

std::string utc_now();   // e.g. 2026-12-13T09:15:26Z

}  // namespace surge
