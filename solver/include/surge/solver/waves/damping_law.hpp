// What every passive absorber of execution/special/damping shares (Altomare et al. 2017,
// Coastal Eng. 127, eq. 12): after every step each fluid particle's velocity is reduced,
//     v_c <- v_c (1 - dt redumax s^2 f_c),
// where s in [0, 1] says how far into the absorber the particle is and f_c = factorxyz.
// The factor is kept in [0, 1], so a long step stops a particle instead of reversing it.
// A zone type (plane, box, cylinder) only says what s^2 is: `strength`.
#pragma once

#include "surge/core/case_model.hpp"

#include <memory>
#include <vector>

namespace surge::solver {

class DampingLaw {
public:
    virtual ~DampingLaw() = default;
    // s^2 at r: the fraction of redumax that applies there (0 outside the absorber).
    virtual double strength(const Vec3& r) const = 0;
    // The factor multiplying each velocity component of a fluid particle at r after a step
    // of dt; (1, 1, 1) outside the absorber.
    Vec3 velocity_factor(const Vec3& r, double dt) const;

protected:
    // Throws RunError naming `what` when redumax or overlimit is negative.
    DampingLaw(const char* what, double redumax, double overlimit, const Vec3& factorxyz);
    double redumax_, overlimit_;
    Vec3 factorxyz_;
};

// Every absorber of the case: its dampingzone, then dampingbox, then dampingcylinder
// elements, each in document order. Where two overlap their factors multiply, so the order
// changes only the rounding.
std::vector<std::unique_ptr<DampingLaw>> make_damping_laws(const CaseModel& model);

}  // namespace surge::solver
