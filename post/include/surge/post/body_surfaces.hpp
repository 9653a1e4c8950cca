// Floating bodies as solids for ParaView: each body's real surface (the solid gencase drew,
// grown by dp/2 as for ODE contact, solver/floating_geometry.hpp) moved rigidly to where its
// particles are in a part file.
//
// The pose is the least-squares rigid motion (Umeyama 1991, no scaling) taking the body's
// particles from their positions in case.h5 to those in the part file, so a body is drawn
// exactly where its particles are, from the part files alone.
#pragma once

#include "surge/core/case_model.hpp"
#include "surge/core/vtk_io.hpp"
#include "surge/post/parts.hpp"

#include <Eigen/Geometry>

#include <map>
#include <vector>

namespace surge::post {

struct BodySurface {
    int mk = 0;                                   // absolute mk of the body's particles
    std::vector<Eigen::Vector3d> vertices;        // at t = 0, world frame
    std::vector<std::vector<std::int32_t>> faces;
    std::vector<std::uint32_t> particle_ids;
    std::vector<Eigen::Vector3d> particles0;      // the body's particles at t = 0
};

// One surface per floating body of the case (model with particles, from read_case_file).
// In 2-D the box's y extent (drawn across the whole y range) is drawn dp thick, centred on
// the particles' plane. RunError when a body has no recorded solid.
std::vector<BodySurface> body_surfaces(const CaseModel& model);

// Rigid motion (rotation, translation) with x_now = R x0 + t for the body in this part;
// RunError naming the part file when fewer than 3 of the body's particles are in it.
Eigen::Isometry3d body_pose(const BodySurface& body, const Part& part,
                            const std::map<std::uint32_t, std::size_t>& index_of_id);

// All bodies moved to the part's poses, with cell data "Mk".
VtkPolygons bodies_at(const std::vector<BodySurface>& bodies, const Part& part);

}  // namespace surge::post
