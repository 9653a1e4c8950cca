// Tait equation of state (Monaghan 1994; Batchelor 1967), docs/design.md §3:
//   p = B [(rho/rho0)^gamma - 1],  B = c0^2 rho0 / gamma.
#pragma once

#include <cmath>

namespace surge::solver {

struct TaitEos {
    float rho0 = 1000, b = 0, gamma = 7;
    bool gamma7 = true;   // gamma = 7 evaluated by three multiplications
    TaitEos() = default;
    TaitEos(double rho0_, double b_, double gamma_)
        : rho0(float(rho0_)), b(float(b_)), gamma(float(gamma_)), gamma7(gamma_ == 7.0) {}
    float pressure(float rho) const {
        const float x = rho / rho0;
        if (gamma7) {
            const float x2 = x * x, x3 = x2 * x;
            return b * (x3 * x3 * x - 1.f);
        }
        return b * (std::pow(x, gamma) - 1.f);
    }
    // The inverse, rho = rho0 (1 + p/B)^(1/gamma).
    double density(double p) const {
        return double(rho0) * std::pow(1.0 + p / double(b), 1.0 / double(gamma));
    }
};

}  // namespace surge::solver
