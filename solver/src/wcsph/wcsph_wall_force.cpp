// Wcsph: the fluid force on a group of boundary particles (force gauges, run_gauges.hpp).
// Each particle's a_k is the floating bodies' (bodies/floating_force.hpp): the scheme's
// wall-force terms over its fluid neighbours, which are exactly minus what the particle does
// to the fluid, so F is the fluid's reaction on the wall. The grid is the sort's at the end
// of the step (no drift); the pressures are refreshed from the densities of now.
#include "surge/solver/bodies/floating_force.hpp"
#include "surge/solver/schemes/registry.hpp"
#include "surge/solver/wcsph/wcsph.hpp"

namespace surge::solver {

template <int D>
Vec3 Wcsph<D>::fluid_force_on(int mk) {
    compute_pressure();   // the next interaction computes the same pressures again
    const ParticleView<D> pv = view();
    std::vector<std::uint32_t> target;
    for (std::size_t i = 0; i < nbound_; ++i)
        if (p_.mk[i] == mk) target.push_back(std::uint32_t(i));
    std::vector<VecN<D, float>> acc(target.size());
    with_kernel<D>(kernel_, ph_.h, [&](auto kern) {
        with_scheme(ph_, [&](auto scheme) {
            using Scheme = decltype(scheme);
            using Terms = typename Scheme::WallForceTerms;
            const typename Terms::Params params = Scheme::wall_force_params(ph_, pv);
#pragma omp parallel for schedule(dynamic, 64) if (target.size() > 512)
            for (std::size_t j = 0; j < target.size(); ++j)
                acc[j] = wall_particle_acceleration<D, decltype(kern), Terms>(kern, ph_, params, grid_, pv, target[j]);
        });
    });
    // Serial, in the particle order (sorted by cell): the same sum for any thread count.
    Vec3 f(0, 0, 0);
    for (const VecN<D, float>& a : acc)
        for (int k = 0; k < D; ++k) f[axis_of<D>(k)] += double(ph_.mass_bound) * double(a[k]);
    return f;
}

template Vec3 Wcsph<2>::fluid_force_on(int);
template Vec3 Wcsph<3>::fluid_force_on(int);

}  // namespace surge::solver
