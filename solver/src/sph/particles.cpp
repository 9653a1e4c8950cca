// ParticleSoA: storage, permutation and memory count.
#include "surge/solver/sph/particles.hpp"

#include <cstring>

namespace surge::solver {

template <class T>
static void permute_one(std::vector<T>& v, const std::vector<std::uint32_t>& perm,
                        std::vector<unsigned char>& tmp) {
    if (v.empty()) return;
    tmp.resize(perm.size() * sizeof(T));
    T* out = reinterpret_cast<T*>(tmp.data());
    for (std::size_t i = 0; i < perm.size(); ++i) out[i] = v[perm[i]];
    v.resize(perm.size());
    std::memcpy(v.data(), out, perm.size() * sizeof(T));
}

template <int D>
void ParticleSoA<D>::resize(std::size_t n) {
    pos.resize(n);
    vel.resize(n);
    rho.resize(n);
    id.resize(n);
    type.resize(n);
    mk.resize(n);
    normal.resize(n);
    ref.resize(n);
}

template <int D>
void ParticleSoA<D>::permute(const std::vector<std::uint32_t>& perm,
                             std::vector<unsigned char>& tmp) {
    permute_one(pos, perm, tmp);
    permute_one(vel, perm, tmp);
    permute_one(rho, perm, tmp);
    permute_one(id, perm, tmp);
    permute_one(type, perm, tmp);
    permute_one(mk, perm, tmp);
    permute_one(normal, perm, tmp);
    permute_one(ref, perm, tmp);
    permute_one(vel_m1, perm, tmp);
    permute_one(rho_m1, perm, tmp);
}

template <int D>
std::size_t ParticleSoA<D>::memory_bytes() const {
    return pos.capacity() * sizeof(pos[0]) + vel.capacity() * sizeof(vel[0]) +
           rho.capacity() * 4 + id.capacity() * 4 + type.capacity() + mk.capacity() * 2 +
           normal.capacity() * sizeof(normal[0]) + ref.capacity() * 4 +
           vel_m1.capacity() * sizeof(vel[0]) + rho_m1.capacity() * 4;
}

template struct ParticleSoA<2>;
template struct ParticleSoA<3>;

}  // namespace surge::solver
