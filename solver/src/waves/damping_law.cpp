#include "surge/solver/waves/damping_law.hpp"

#include "surge/core/errors.hpp"
#include "surge/solver/waves/damping_box.hpp"
#include "surge/solver/waves/damping_cylinder.hpp"
#include "surge/solver/waves/damping_zone.hpp"

#include <algorithm>
#include <string>

namespace surge::solver {

DampingLaw::DampingLaw(const char* what, double redumax, double overlimit, const Vec3& factorxyz)
    : redumax_(redumax), overlimit_(overlimit), factorxyz_(factorxyz) {
    if (!(redumax >= 0)) throw RunError(std::string(what) + ": redumax must not be negative");
    if (!(overlimit >= 0)) throw RunError(std::string(what) + ": overlimit must not be negative");
}

Vec3 DampingLaw::velocity_factor(const Vec3& r, double dt) const {
    const double red = dt * redumax_ * strength(r);
    Vec3 f;
    for (int c = 0; c < 3; ++c) f[c] = std::clamp(1 - red * factorxyz_[c], 0.0, 1.0);
    return f;
}

std::vector<std::unique_ptr<DampingLaw>> make_damping_laws(const CaseModel& model) {
    std::vector<std::unique_ptr<DampingLaw>> laws;
    for (const DampingZone& z : model.damping) laws.push_back(std::make_unique<DampingZoneLaw>(z));
    for (const DampingBox& b : model.damping_boxes) laws.push_back(std::make_unique<DampingBoxLaw>(b));
    for (const DampingCylinder& c : model.damping_cylinders)
        laws.push_back(std::make_unique<DampingCylinderLaw>(c));
    return laws;
}

}  // namespace surge::solver
