// What the solver takes on trust, checked before the first step: a NaN position would
// abort the rigid-body library (ODE) or run on and write NaN into every part file, and one
// particle far outside the domain sizes the neighbour grid to the whole of it (bad_alloc)
// or leaves the run "finished" with no particles.
#pragma once

#include "surge/core/case_model.hpp"

#include <string>

namespace surge::solver {

// Every particle of the case has a finite position, velocity, density and mass, a density
// and mass > 0, and (when the case has a simulation domain) lies inside it. RunError naming
// `file`, the first offending particle (id, type, mk, value) and how many others there are.
void check_initial_particles(const CaseModel& model, const std::string& file);

}  // namespace surge::solver
