// Collision shapes for ODE from the solids gencase drew (CaseModel::solids).
//
// A solid is recorded as drawn: its outer particles sit on that surface, and the real
// surface of the wall or body lies dp/2 beyond (docs/design.md §3, boundaries). Contact must
// happen at the real surfaces, so every shape is grown outward by r = dp/2.
#pragma once

#include "surge/core/case_model.hpp"
#include "surge/solver/bodies/rigid_world.hpp"

namespace surge::solver {

// A drawn box grown by r on every side: size + 2r, same centre and rotation.
CollisionGeometry grown_box(const SolidGeometry& solid, double r);

// A closed triangle mesh offset outward by r. Every face plane moves by r along its
// outward normal and each vertex goes to the point that keeps its distinct incident
// planes (up to three, e.g. a prism corner) at distance r: the minimum-norm solution of
// n_i·d = r, which is exact for convex corners with at most three distinct planes and
// the usual vertex-normal offset for a single plane. Inward-oriented meshes (negative
// signed volume) are detected and offset outward all the same.
CollisionGeometry offset_mesh(const SolidGeometry& solid, double r);

// Either of the two by the solid's kind ("box" or "mesh"); RunError for another kind.
CollisionGeometry collision_shape(const SolidGeometry& solid, double r);

}  // namespace surge::solver
