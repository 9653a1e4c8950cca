// Linear transfer functions H/S of wavemakers: the height H of the progressive wave a paddle
// makes far from it when its still-water point moves X(t) = S/2 sin(w t), in water of depth d.
//
// For a paddle whose displacement at height z (bed at z = -d, still water at 0) is
// X(t) f(z), f(0) = 1, linear wavemaker theory (Biesel 1951; Dean & Dalrymple 1991,
// sec. 6.2, whose forms for the piston and the bottom-hinged flap this generalises) gives
//     H / S = 4 sinh(kd) / (sinh(2kd) + 2kd) * k int_{-d}^{0} f(z) cosh(k(d + z)) dz.
// Piston, f = 1:
//     H / S = 2 sinh^2(kd) / (sinh(kd) cosh(kd) + kd).
// Flap hinged at height a above the bed (DualSPHysics' variabledraft; a < 0: below the bed),
// lever l = d - a, f = (z + l) / l above the hinge and 0 below it:
//     H / S = 4 sinh(kd) / (sinh(2kd) + 2kd) * (sinh(kd) - (cosh(kd) - cosh(k a+)) / (k l)),
//     a+ = max(a, 0);
// a = 0 is Dean & Dalrymple's flap, -> kd/2 in shallow water (half the piston's kd) and -> 2
// in deep water; a -> -infinity tends to the piston.
#pragma once

namespace surge::solver {

// What moves the water: a piston (flap false) or a flap hinged at hinge_height above the bed.
struct PaddleShape {
    bool flap = false;
    double hinge_height = 0;   // m above the bed (negative: below it); flap only
};

// Biesel's piston transfer function H/S at kd.
double piston_transfer(double kd);
// The flap's H/S for wave number k, depth d and hinge height a (< d).
double flap_transfer(double k, double depth, double hinge_height);
// The transfer function of `shape`.
double paddle_transfer(const PaddleShape& shape, double k, double depth);
// Throws std::invalid_argument for a flap whose hinge is not below the still water (< depth).
void check_paddle_shape(const PaddleShape& shape, double depth);

}  // namespace surge::solver
