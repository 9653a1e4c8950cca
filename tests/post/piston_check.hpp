// What the short wavemaker runs check of a piston: every moving particle of `last` stands x
// further along the case's x axis than in `first`, to the float precision of the part file
// (1e-6 m). Returns the number of moving particles, for the caller to check.
#pragma once

#include "surge/post/parts.hpp"

#include <gtest/gtest.h>

#include <map>

namespace surge::test {

inline std::size_t expect_pistons_moved(const post::Part& first, const post::Part& last, double x) {
    std::map<std::uint32_t, double> x0;
    for (std::size_t i = 0; i < first.size(); ++i)
        if (first.type[i] == ParticleType::Moving) x0[first.id[i]] = first.pos[3 * i];
    for (std::size_t i = 0; i < last.size(); ++i)
        if (last.type[i] == ParticleType::Moving) {
            EXPECT_NEAR(last.pos[3 * i] - x0[last.id[i]], x, 1e-6) << "particle " << last.id[i];
        }
    return x0.size();
}

}  // namespace surge::test
