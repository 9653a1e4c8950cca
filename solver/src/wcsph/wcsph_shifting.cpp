// Wcsph: particle shifting (terms/shifting.hpp). The pair loop sums ∇C and ∇·r per fluid
// particle; here the case's settings are checked, the walls that cancel the shift are
// marked for the pair loop, and the sums become the displacement δr that the corrector
// (symplectic) or the Verlet step adds to the position update (wcsph_step.cpp).
#include "surge/core/errors.hpp"
#include "surge/solver/wcsph/wcsph.hpp"

#include <cmath>
#include <string>

namespace surge::solver {

constexpr std::size_t kShiftParallelMin = 2048;   // as the other per-particle loops

template <int D>
void Wcsph<D>::setup_shifting(const Parameters& par, double dp) {
    if (par.shifting < 0 || par.shifting > 3)
        throw RunError("execution/parameters Shifting=" + std::to_string(par.shifting) +
                       " (expected 0 none, 1 ignore boundary, 2 ignore fixed or 3 full)");
    if (!(par.shift_tfs >= 0 && par.shift_tfs < D))
        throw RunError("execution/parameters ShiftTFS=" + std::to_string(par.shift_tfs) +
                       " (expected 0 for none, or a threshold below " + std::to_string(D) +
                       (D == 2 ? ", typically 1.5 in 2-D)" : ", typically 2.75 in 3-D)"));
    if (!std::isfinite(par.shift_coef))
        throw RunError("execution/parameters ShiftCoef is not a finite number");
    ph_.shifting = par.shifting;
    shift_law_.coef = float(par.shift_coef);
    shift_law_.h = ph_.h;
    shift_law_.tfs = float(par.shift_tfs);
    shift_law_.max_dist = float(dp * 0.1);   // DualSPHysics' largest shift per step
    shift_zones_ = ShiftingZones<D>(par.shifting_zones);
}

// Per particle index: 1 where a boundary particle cancels its fluid neighbours' shift.
// Boundary particles are re-sorted every step, so the marks are redone with each interaction.
template <int D>
const std::uint8_t* Wcsph<D>::shift_cancels() {
    const std::size_t nb = nbound_;
    shift_cancels_.assign(nb + kPad, 0);
    for (std::size_t i = 0; i < nb; ++i)
        shift_cancels_[i] = wall_cancels_shift(ph_.shifting, p_.type[i]) ? 1 : 0;
    return shift_cancels_.data();
}

// δr of every fluid particle from the sums of the last interaction, with the velocities
// the particles have now (symplectic corrector: v at n + ½) and the step's dt.
template <int D>
void Wcsph<D>::shift_displacements(double dt) {
    const std::size_t n = p_.size(), nb = nbound_;
    shift_dr_.resize(n);
    // Shifting zones: a particle outside all of them, where it stands now, is not shifted.
#pragma omp parallel for schedule(static) if (n > kShiftParallelMin)
    for (std::size_t i = nb; i < n; ++i)
        shift_dr_[i] = shift_zones_.contains(to3(p_.pos(i))) ? shift_law_.displacement<D>(shift_[i], p_.vel(i), dt)
                                                             : VecN<D, float>::zero();
}

template void Wcsph<2>::setup_shifting(const Parameters&, double);
template void Wcsph<3>::setup_shifting(const Parameters&, double);
template const std::uint8_t* Wcsph<2>::shift_cancels();
template const std::uint8_t* Wcsph<3>::shift_cancels();
template void Wcsph<2>::shift_displacements(double);
template void Wcsph<3>::shift_displacements(double);

}  // namespace surge::solver
