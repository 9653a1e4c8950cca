// ParticleSoA: storage, parallel permutation and memory count.
#include "surge/solver/sph/particles.hpp"

namespace surge::solver {
namespace {

constexpr std::size_t kParallelMin = 4096;

// v[0, m) = old v[perm[0, m)], keeping `extra` entries past m (the padding, rewritten later).
template <class T>
void permute_one(std::vector<T>& v, const std::uint32_t* perm, std::size_t m, std::size_t extra,
                 std::vector<unsigned char>& tmp) {
    if (v.empty()) return;
    tmp.resize(m * sizeof(T));
    T* out = reinterpret_cast<T*>(tmp.data());
    if (v.size() < m + extra) v.resize(m + extra);   // before the gather: it may reallocate
    T* in = v.data();
    // The copy back runs in parallel too (as one memcpy it ran on one thread).
#pragma omp parallel if (m > kParallelMin)
    {
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < m; ++i) out[i] = in[perm[i]];
#pragma omp for schedule(static)
        for (std::size_t i = 0; i < m; ++i) in[i] = out[i];
    }
    v.resize(m + extra);
}

}  // namespace

template <int D>
void ParticleSoA<D>::resize(std::size_t n, std::size_t nb, bool verlet) {
    for (int k = 0; k < D; ++k) {
        x[k].resize(n + kPad);
        v[k].resize(n + kPad);
    }
    rho.resize(n + kPad);
    id.resize(n);
    type.resize(n);
    mk.resize(n);
    normal.resize(nb);
    ref.resize(nb);
    vel_m1.resize(verlet ? n : 0);
    rho_m1.resize(verlet ? n : 0);
    pad();
}

template <int D>
void ParticleSoA<D>::pad() {
    const std::size_t n = size();
    for (std::size_t i = n; i < n + kPad; ++i) {
        for (int k = 0; k < D; ++k) {
            x[k][i] = 1e30;
            v[k][i] = 0;
        }
        rho[i] = 1;
        for (auto& t : sps_tau)
            if (!t.empty()) t[i] = 0;
    }
}

template <int D>
void ParticleSoA<D>::permute(const std::vector<std::uint32_t>& perm, std::size_t nb,
                             std::vector<unsigned char>& tmp) {
    const std::size_t m = perm.size();
    const std::uint32_t* p = perm.data();
    for (int k = 0; k < D; ++k) {
        permute_one(x[k], p, m, kPad, tmp);
        permute_one(v[k], p, m, kPad, tmp);
    }
    permute_one(rho, p, m, kPad, tmp);
    permute_one(id, p, m, 0, tmp);
    permute_one(type, p, m, 0, tmp);
    permute_one(mk, p, m, 0, tmp);
    permute_one(normal, p, nb, 0, tmp);
    permute_one(ref, p, nb, 0, tmp);
    permute_one(vel_m1, p, m, 0, tmp);
    permute_one(rho_m1, p, m, 0, tmp);
    for (auto& t : sps_tau) permute_one(t, p, m, kPad, tmp);
    pad();
}

template <int D>
std::size_t ParticleSoA<D>::memory_bytes() const {
    auto cap = [](const auto& a) { return a.capacity() * sizeof(a[0]); };
    std::size_t b = cap(rho) + cap(id) + cap(type) + cap(mk) + cap(normal) + cap(ref) +
                    cap(vel_m1) + cap(rho_m1);
    for (int k = 0; k < D; ++k) b += cap(x[k]) + cap(v[k]);
    for (const auto& t : sps_tau) b += cap(t);
    return b;
}

template struct ParticleSoA<2>;
template struct ParticleSoA<3>;

}  // namespace surge::solver
