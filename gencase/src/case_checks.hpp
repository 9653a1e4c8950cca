// Checks of a generated case that is legal but evidently not what was meant; each finding
// is a warning line (printed by gencase and kept in case_summary.json), never an error.
#pragma once

#include "surge/core/case_model.hpp"

#include <string>
#include <vector>

namespace surge::gencase {

// A floating body denser than the fluid whose highest particle is above the highest fluid
// particle beside it (within 2 dp of its extent across the flow) pierces the free surface:
// a boulder placed too high or too far up a slope, which also stops a fill at it. Bodies
// lighter than the fluid float with their top out of the water and are not reported.
void warn_bodies_piercing_surface(const CaseModel& m, std::vector<std::string>& warnings);

}  // namespace surge::gencase
