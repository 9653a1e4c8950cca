#include "surge/solver/waves/paddle_transfer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace surge::solver {

double piston_transfer(double kd) {
    const double s = std::sinh(kd), c = std::cosh(kd);
    return 2 * s * s / (s * c + kd);
}

double flap_transfer(double k, double depth, double hinge_height) {
    const double kd = k * depth, kl = k * (depth - hinge_height), s = std::sinh(kd);
    const double moment = s - (std::cosh(kd) - std::cosh(k * std::max(hinge_height, 0.0))) / kl;
    return 4 * s * moment / (std::sinh(2 * kd) + 2 * kd);
}

double paddle_transfer(const PaddleShape& shape, double k, double depth) {
    return shape.flap ? flap_transfer(k, depth, shape.hinge_height) : piston_transfer(k * depth);
}

void check_paddle_shape(const PaddleShape& shape, double depth) {
    if (shape.flap && !(shape.hinge_height < depth))
        throw std::invalid_argument("the flap's hinge (variabledraft) must lie below the still water (< depth)");
}

}  // namespace surge::solver
