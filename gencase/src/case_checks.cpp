#include "case_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace surge::gencase {

void warn_bodies_piercing_surface(const CaseModel& m, std::vector<std::string>& warnings) {
    const ParticleArrays& p = m.particles;
    const double dp = m.dp, inf = std::numeric_limits<double>::infinity();
    for (const FloatingBody& b : m.floatings) {
        if (b.particle_count == 0) continue;
        const double volume = static_cast<double>(b.particle_count) * std::pow(dp, m.dim);
        if (!(b.mass / volume > m.constants.rhop0)) continue;   // it floats: its top may be dry
        const auto mk = static_cast<std::uint16_t>(m.mkboundfirst + b.mkbound);
        Vec3 lo(inf, inf, inf), hi(-inf, -inf, -inf);
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p.type[i] == ParticleType::Floating && p.mk[i] == mk) {
                lo = lo.cwiseMin(p.position(i));
                hi = hi.cwiseMax(p.position(i));
            }
        if (!(hi.z() >= lo.z())) continue;
        // The water beside the body: fluid over its extent in x (and y), grown by 2 dp.
        const double margin = 2 * dp + 1e-9 * dp;
        double water = -inf;
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p.type[i] != ParticleType::Fluid) continue;
            const Vec3 r = p.position(i);
            if (r.x() < lo.x() - margin || r.x() > hi.x() + margin) continue;
            if (m.dim == 3 && (r.y() < lo.y() - margin || r.y() > hi.y() + margin)) continue;
            water = std::max(water, r.z());
        }
        if (!(water > -inf) || hi.z() <= water + 1e-6 * dp) continue;   // dry, or submerged
        std::ostringstream os;
        os.precision(6);
        os << "floating body mkbound " << b.mkbound << (b.name.empty() ? "" : " (" + b.name + ")")
           << " pierces the free surface: its highest particle is at z = " << hi.z()
           << " m, above the water beside it (highest fluid particle z = " << water
           << " m). A body denser than water with its top out of the water was probably placed "
              "too high or too far up the slope, and it stops a fill at it";
        warnings.push_back(os.str());
    }
}

}  // namespace surge::gencase
