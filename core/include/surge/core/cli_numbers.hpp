// Numeric command-line options, checked the same way everywhere: a finite number in the
// option's range, the message naming the option (CLI11 prefixes it) and what was expected.
// CLI11's own PositiveNumber / NonNegativeNumber let NaN through and print DBL_MAX as 309
// digits. Header-only, for the cli_*.cpp files that already use CLI11.
#pragma once

#include "surge/core/errors.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

namespace surge::cli {

// x with lo < x (lo_open) or lo <= x, and x <= hi; hi = +inf means no upper bound.
inline CLI::Validator number_in(double lo, double hi, bool lo_open = false) {
    auto g = [](double v) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", v);
        return std::string(buf);
    };
    std::string range;
    if (std::isfinite(lo)) range = std::string(lo_open ? "> " : ">= ") + g(lo);
    if (std::isfinite(hi)) range += (range.empty() ? "<= " : " and <= ") + g(hi);
    if (range.empty()) range = "(any finite value)";
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (text.empty() || end != text.c_str() + text.size())
                return "'" + shown(text) + "' is not a number (expected a number " + range + ")";
            if (!std::isfinite(v))
                return "'" + shown(text) + "' is not a finite number (expected a number " + range + ")";
            if ((lo_open ? !(v > lo) : !(v >= lo)) || v > hi)
                return "expected a number " + range + ", got " + shown(text);
            return {};
        },
        "NUMBER " + range);
}

inline constexpr double kNoLimit = std::numeric_limits<double>::infinity();
inline const CLI::Validator kPositive = number_in(0, kNoLimit, true);
inline const CLI::Validator kNonNegative = number_in(0, kNoLimit, false);
inline const CLI::Validator kFinite = number_in(-kNoLimit, kNoLimit);

}  // namespace surge::cli
