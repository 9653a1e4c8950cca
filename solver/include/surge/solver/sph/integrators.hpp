// Time integration of one particle (docs/design.md §3), shared by the solver and the tests.
//
// Symplectic position-Verlet (Leimkuhler et al. 1996; DualSPHysics StepAlgorithm 2):
//   predictor  r½ = r + dt/2 v,   v½ = v + dt/2 F,   ρ½ = ρ + dt/2 Dρ        (forces at n)
//   corrector  v¹ = v + dt F½,    r¹ = r + dt/2 (v + v¹),
//              ρ¹ = ρ (2 − ε)/(2 + ε),  ε = −(Dρ½/ρ½) dt                      (forces at ½)
// Verlet (Verlet 1967; StepAlgorithm 1):
//   r¹ = r + dt v + dt²/2 F,  v¹ = v⁻¹ + 2 dt F,  ρ¹ = ρ⁻¹ + 2 dt Dρ, and every VerletSteps
//   an Euler step v¹ = v + dt F, ρ¹ = ρ + dt Dρ to decouple the odd and even sequences.
// Positions are double: increments are summed in double so a particle far from the origin
// keeps its sub-dp motion.
#pragma once

#include "surge/solver/sph/vec.hpp"

namespace surge::solver {

// ρ¹ = ρ (2 − ε)/(2 + ε), ε = −(Dρ½/ρ½) dt: the (1,1) Padé form of ρ exp(−ε), second order.
inline float symplectic_density(float rho0, float rho_half, float drho_half, double dt) {
    const double eps = -double(drho_half) / double(rho_half) * dt;
    return float(double(rho0) * (2.0 - eps) / (2.0 + eps));
}

template <int D>
inline void symplectic_predict(const VecN<D, double>& r0, const VecN<D, float>& v0, float rho0,
                               const VecN<D, float>& f, float drho, double dt,
                               VecN<D, double>& r, VecN<D, float>& v, float& rho) {
    const double h = 0.5 * dt;
    const float hf = float(h);
    for (int k = 0; k < D; ++k) {
        r[k] = r0[k] + h * double(v0[k]);
        v[k] = v0[k] + hf * f[k];
    }
    rho = rho0 + hf * drho;
}

template <int D>
inline void symplectic_correct(const VecN<D, double>& r0, const VecN<D, float>& v0, float rho0,
                               float rho_half, const VecN<D, float>& f_half, float drho_half,
                               double dt, VecN<D, double>& r, VecN<D, float>& v, float& rho) {
    const float dtf = float(dt);
    for (int k = 0; k < D; ++k) {
        v[k] = v0[k] + dtf * f_half[k];
        r[k] = r0[k] + 0.5 * dt * (double(v0[k]) + double(v[k]));
    }
    rho = symplectic_density(rho0, rho_half, drho_half, dt);
}

template <int D>
inline void verlet_step(bool euler, const VecN<D, float>& v_m1, float rho_m1,
                        const VecN<D, float>& f, float drho, double dt, VecN<D, double>& r,
                        VecN<D, float>& v, float& rho) {
    const float dtf = float(dt);
    for (int k = 0; k < D; ++k) {
        r[k] += dt * double(v[k]) + 0.5 * dt * dt * double(f[k]);
        v[k] = euler ? v[k] + dtf * f[k] : v_m1[k] + 2.f * dtf * f[k];
    }
    rho = euler ? rho + dtf * drho : rho_m1 + 2.f * dtf * drho;
}

}  // namespace surge::solver
