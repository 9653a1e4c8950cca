#include "surge/core/case_model.hpp"

namespace surge {

const char* to_string(ParticleType t) {
    switch (t) {
        case ParticleType::Fixed: return "fixed";
        case ParticleType::Moving: return "moving";
        case ParticleType::Floating: return "floating";
        case ParticleType::Fluid: return "fluid";
    }
    return "unknown";
}

void ParticleArrays::reserve(std::size_t n) {
    id.reserve(n);
    pos.reserve(3 * n);
    vel.reserve(3 * n);
    rho.reserve(n);
    mass.reserve(n);
    type.reserve(n);
    mk.reserve(n);
    normal.reserve(3 * n);
}

void ParticleArrays::push_back(std::uint32_t pid, const Vec3& p, const Vec3& v, float density,
                               float m, ParticleType t, std::uint16_t mkvalue, const Vec3& n) {
    id.push_back(pid);
    for (int k = 0; k < 3; ++k) {
        pos.push_back(p[k]);
        vel.push_back(static_cast<float>(v[k]));
        normal.push_back(static_cast<float>(n[k]));
    }
    rho.push_back(density);
    mass.push_back(m);
    type.push_back(t);
    mk.push_back(mkvalue);
}

std::vector<int> CaseModel::wavemaker_mkbounds() const {
    std::vector<int> out;
    for (const auto& p : pistons) out.push_back(p.mkbound);
    for (const auto& p : regular_pistons) out.push_back(p.mkbound);
    for (const auto& p : spectrum_pistons) out.push_back(p.mkbound);
    for (const auto& p : regular_flaps) out.push_back(p.wave.mkbound);
    for (const auto& p : spectrum_flaps) out.push_back(p.wave.mkbound);
    return out;
}

}  // namespace surge
