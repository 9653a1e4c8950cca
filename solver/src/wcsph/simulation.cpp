#include "surge/solver/simulation.hpp"

#include "surge/core/errors.hpp"
#include "surge/solver/wcsph/wcsph.hpp"

namespace surge::solver {

const char* to_string(ExclusionReason r) {
    switch (r) {
        case ExclusionReason::DensityLow: return "density below RhopOutMin";
        case ExclusionReason::DensityHigh: return "density above RhopOutMax";
        case ExclusionReason::NonFinite: return "non-finite value";
        case ExclusionReason::OutOfDomain: return "out of domain";
        case ExclusionReason::None: return "none";
    }
    return "unknown";
}

const char* to_string(Phase p) {
    switch (p) {
        case Phase::NeighbourSearch: return "neighbour_search";
        case Phase::Boundary: return "mdbc";
        case Phase::Interaction: return "interaction";
        case Phase::Integration: return "integration";
        case Phase::Bodies: return "bodies";
        case Phase::Output: return "output";
        case Phase::Count: break;
    }
    return "unknown";
}

std::unique_ptr<Simulation> Simulation::create(const CaseModel& model) {
    if (model.particles.size() == 0) throw RunError("case '" + model.name + "' has no particles");
    if (model.dim == 2) return std::make_unique<Wcsph<2>>(model);
    if (model.dim == 3) return std::make_unique<Wcsph<3>>(model);
    throw RunError("case '" + model.name + "': dimension " + std::to_string(model.dim) +
                   " (expected 2 or 3)");
}

Vec3 Simulation::fluid_force_on(int mk) {
    throw RunError("this solver cannot measure the fluid force on mk " + std::to_string(mk));
}

}  // namespace surge::solver
