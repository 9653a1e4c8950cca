// Adds the wall time of a scope to one phase of PhaseTimes (simulation.hpp).
#pragma once

#include "surge/solver/simulation.hpp"

#include <chrono>

namespace surge::solver {

class PhaseTimer {
public:
    PhaseTimer(PhaseTimes& times, Phase phase)
        : slot_(times[phase]), start_(std::chrono::steady_clock::now()) {}
    ~PhaseTimer() {
        slot_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    PhaseTimer(const PhaseTimer&) = delete;
    PhaseTimer& operator=(const PhaseTimer&) = delete;

private:
    double& slot_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace surge::solver
