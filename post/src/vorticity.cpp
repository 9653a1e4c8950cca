#include "surge/post/vorticity.hpp"

#include "surge/solver/sph/kernels.hpp"

#include <Eigen/Core>

#include <cmath>
#include <unordered_map>

namespace surge::post {

namespace {

// Bins of size 2h keyed by integer cell coordinates: a plain hash grid is enough for a post
// tool that runs once per part file.
struct CellKey {
    long long x, y, z;
    bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash {
    std::size_t operator()(const CellKey& k) const {
        return std::size_t(k.x * 73856093LL) ^ std::size_t(k.y * 19349663LL) ^ std::size_t(k.z * 83492791LL);
    }
};

template <class Kernel>
std::vector<float> curl(const Part& p, const std::vector<float>& mass, double h, const Kernel& kern) {
    const std::size_t n = p.size();
    std::vector<float> out(3 * n, 0.f);
    const double cell = 2 * h;
    auto key = [&](std::size_t i) {
        return CellKey{(long long)std::floor(p.pos[3 * i] / cell), (long long)std::floor(p.pos[3 * i + 1] / cell),
                       (long long)std::floor(p.pos[3 * i + 2] / cell)};
    };
    std::unordered_map<CellKey, std::vector<std::size_t>, CellHash> grid;
    for (std::size_t i = 0; i < n; ++i)
        if (p.type[i] == ParticleType::Fluid) grid[key(i)].push_back(i);
    const double r2max = 4 * h * h;
#pragma omp parallel for schedule(dynamic, 256)
    for (long long ia = 0; ia < (long long)n; ++ia) {
        const std::size_t a = std::size_t(ia);
        if (p.type[a] != ParticleType::Fluid) continue;
        const CellKey ka = key(a);
        const Eigen::Vector3d ra(p.pos[3 * a], p.pos[3 * a + 1], p.pos[3 * a + 2]);
        const Eigen::Vector3d va(p.vel[3 * a], p.vel[3 * a + 1], p.vel[3 * a + 2]);
        Eigen::Vector3d w = Eigen::Vector3d::Zero();
        for (long long dz = -1; dz <= 1; ++dz)
            for (long long dy = -1; dy <= 1; ++dy)
                for (long long dx = -1; dx <= 1; ++dx) {
                    const auto it = grid.find(CellKey{ka.x + dx, ka.y + dy, ka.z + dz});
                    if (it == grid.end()) continue;
                    for (std::size_t b : it->second) {
                        if (b == a) continue;
                        const Eigen::Vector3d rab = ra - Eigen::Vector3d(p.pos[3 * b], p.pos[3 * b + 1], p.pos[3 * b + 2]);
                        const double r2 = rab.squaredNorm();
                        if (r2 >= r2max) continue;
                        const double fac = kern.fac(float(std::sqrt(r2)));   // grad_a W = fac r_ab
                        const Eigen::Vector3d vab = va - Eigen::Vector3d(p.vel[3 * b], p.vel[3 * b + 1], p.vel[3 * b + 2]);
                        w += (double(mass[b]) / double(p.rho[b])) * fac * vab.cross(rab);
                    }
                }
        for (int k = 0; k < 3; ++k) out[3 * a + k] = float(w[k]);
    }
    return out;
}

}  // namespace

std::vector<float> vorticity(const Part& part, const std::vector<float>& mass, double h, int kernel) {
    if (part.dim == 2) {
        if (kernel == 1) return curl(part, mass, h, solver::CubicSplineKernel<2>(h));
        return curl(part, mass, h, solver::WendlandKernel<2>(h));
    }
    if (kernel == 1) return curl(part, mass, h, solver::CubicSplineKernel<3>(h));
    return curl(part, mass, h, solver::WendlandKernel<3>(h));
}

}  // namespace surge::post
