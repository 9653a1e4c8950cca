// Vorticity of the fluid from a part file, the SPH curl of the velocity in difference form
// (Monaghan 1992, Eq. 2.9 applied to the curl; as DualSPHysics PartVTK's "Vor"):
//   (curl v)_a = sum_b (m_b / rho_b) (v_a - v_b) x grad_a W_ab      over fluid neighbours b,
// exact for a rigid rotation on a full support (the difference form removes the constant
// part; the kernel's symmetric support makes the linear part exact). Non-fluid particles
// get zero. In 2-D (x-z plane) only the y component is non-zero.
#pragma once

#include "surge/post/parts.hpp"

#include <vector>

namespace surge::post {

// mass[i]: the mass of particle i of the part (same order). kernel: DualSPHysics Kernel
// (1 cubic spline, 2 Wendland). Returns 3 values per particle.
std::vector<float> vorticity(const Part& part, const std::vector<float>& mass, double h, int kernel);

}  // namespace surge::post
