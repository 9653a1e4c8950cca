// Rotations from three Euler angles (casedef/motion mvrotadvfile and mvpathfile), about the
// axes named by a sequence such as "XYZ" or "ZYZ" (R_X, R_Y, R_Z right-handed rotations
// about the fixed x, y, z axes):
//   extrinsic (about the fixed axes, first a1 about axes[0], then a2, then a3):
//       E = R_3(a3) R_2(a2) R_1(a1)
//   intrinsic (about the body's axes, each turned by the rotations before it):
//       E = R_1(a1) R_2(a2) R_3(a3)
// (the same matrix as the extrinsic sequence read backwards, e.g. intrinsic XYZ (a, b, c) =
// extrinsic ZYX (c, b, a)). With angle rates a', the spatial angular velocity, E' E^T = [w]x:
//   extrinsic: w = a3' e3 + a2' R_3 e2 + a1' R_3 R_2 e1
//   intrinsic: w = a1' e1 + a2' R_1 e2 + a3' R_1 R_2 e3.
#pragma once

#include "surge/core/case_model.hpp"

#include <Eigen/Geometry>
#include <string>

namespace surge::solver {

// Angles in radians; `axes` three of 'X', 'Y', 'Z' (gencase checks them).
Eigen::Matrix3d euler_rotation(const std::string& axes, bool intrinsic, const Vec3& angles);
// The angular velocity (rad/s) of euler_rotation at `angles` when they change at `rates` (rad/s).
Vec3 euler_angular_velocity(const std::string& axes, bool intrinsic, const Vec3& angles, const Vec3& rates);

}  // namespace surge::solver
