// The force laws of the links between rigid bodies (execution/special/chrono link_*), as
// DualSPHysics + Chrono define them (_FmtXML_Chrono.xml: stiffness, damping, rest_length),
// written as small functions of the link's state so that they are tested alone:
//  - linearspring: a spring-damper between a point of each body,
//        F = k (L - L0) + c dL/dt   (tension positive: it pulls the points together);
//  - coulombdamping: a friction force of constant magnitude opposing the change of length,
//        F = F_c sign(dL/dt)        (0 when the length does not change);
//  - hinge and spheric joints' torsional spring-damper about the joint,
//        tau = -(k theta + c dtheta/dt)   (theta: the turn since the start).
#pragma once

#include "surge/core/case_model.hpp"

namespace surge::solver {

// Tension of a linear spring-damper of stiffness k (N/m), damping c (N s/m) and rest length
// L0 (m) at length L and rate dL/dt.
inline double spring_tension(double k, double c, double rest, double length, double rate) {
    return k * (length - rest) + c * rate;
}

// Tension of a Coulomb damper of friction force fc (N) at length rate dL/dt.
inline double coulomb_tension(double fc, double rate) { return rate > 0 ? fc : rate < 0 ? -fc : 0.0; }

// Restoring torque of a torsional spring-damper (k in N m/rad, c in N m s/rad) at turn
// `angle` (rad, or a rotation vector) and turn rate `rate`.
inline double torsion_torque(double k, double c, double angle, double rate) { return -(k * angle + c * rate); }
inline Vec3 torsion_torque(double k, double c, const Vec3& angle, const Vec3& rate) { return -(k * angle + c * rate); }

}  // namespace surge::solver
