// Wcsph: the damping absorbers (waves/damping_law.hpp) applied to the fluid velocities at the
// end of each step, after the integration and before exclusion and the sort, as DualSPHysics
// applies them after its corrector. Each particle's factor depends only on its own position,
// so the result does not depend on the thread count.
#include "surge/solver/sph/phase_timer.hpp"
#include "surge/solver/wcsph/wcsph.hpp"

namespace surge::solver {

constexpr std::size_t kDampingParallelMin = 2048;   // as the other per-particle loops

template <int D>
void Wcsph<D>::apply_damping(double dt) {
    if (damping_.empty()) return;
    PhaseTimer timer(counters_.phases, Phase::Integration);
    const std::size_t n = p_.size();
#pragma omp parallel for schedule(static) if (n > kDampingParallelMin)
    for (std::size_t i = nbound_; i < n; ++i) {
        const Vec3 r = to3(p_.pos(i));
        for (const auto& z : damping_) {
            const Vec3 f = z->velocity_factor(r, dt);
            for (int k = 0; k < D; ++k) p_.v[k][i] *= float(f[axis_of<D>(k)]);
        }
    }
}

template void Wcsph<2>::apply_damping(double);
template void Wcsph<3>::apply_damping(double);

}  // namespace surge::solver
