#include "build_particles.hpp"

#include "initials.hpp"

#include <chrono>
#include <cstdio>
#include <cmath>
#include <limits>
#include <map>

namespace surge::gencase {

double smoothing_length(const Constants& c, int dim, double dp) {
    if (!c.h_auto) return c.h;
    return c.hdp > 0 ? c.hdp * dp : c.coefh * std::sqrt(dim * dp * dp);
}

namespace {

double particle_volume(const CaseModel& m, int lattice) { return std::pow(m.dp, m.dim) / (lattice == 2 ? 2 : 1); }

std::string g6(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

// Resolves the "auto" constants (docs/design.md §3) as GenCase and DualSPHysics do:
//   speedsystem = sqrt(g*hswl), speedsound = coefsound*speedsystem, B = c0^2*rho0/gamma,
//   m = rho0*dp^D for fluid and boundary particles, each unless given with auto="false".
// When B is given, c0 = sqrt(gamma*B/rho0): DualSPHysics' solver derives its speed of sound
// from B (JSph::ConfigConstants), whatever speedsound says.
void resolve_constants(CaseXml& x, CaseModel& m, double fluid_zmin, double fluid_zmax, bool has_fluid) {
    Constants& c = m.constants;
    const double g = c.gravity.norm();
    c.h = smoothing_length(c, m.dim, m.dp);
    if (c.hswl_auto) c.hswl = has_fluid ? fluid_zmax - fluid_zmin : 0;  // GenCase: fluid height
    if (c.speedsystem_auto) c.speedsystem = std::sqrt(g * c.hswl);
    if (c.speedsound_auto) c.speedsound = c.coefsound * c.speedsystem;
    if (c.b_auto) {
        if (!(c.speedsound > 0))
            throw InputError(x.ctx.file, x.root->GetLineNum(), "constantsdef",
                             "cannot compute the speed of sound (no fluid column and no hswl/speedsystem/speedsound/b given)");
        c.cs0 = c.speedsound;
        c.b = c.cs0 * c.cs0 * c.rhop0 / c.gamma;
    } else {
        c.cs0 = std::sqrt(c.gamma * c.b / c.rhop0);
    }
    // A body-centred lattice holds two particles per dp^D: each carries half the volume.
    if (c.massfluid_auto) c.massfluid = c.rhop0 * particle_volume(m, c.lattice_fluid);
    if (c.massbound_auto) c.massbound = c.rhop0 * particle_volume(m, c.lattice_bound);
    // One note per constant the case gives, with what it sets.
    const std::string given = " given (auto=\"false\"): ";
    const bool c0_from_speedsystem = c.speedsound_auto && c.b_auto;
    if (!c.hswl_auto)
        x.notes.push_back("constantsdef hswl " + g6(c.hswl) + " m" + given +
                          (c.speedsystem_auto && c0_from_speedsystem
                               ? "speedsystem = sqrt(|g| hswl) = " + g6(c.speedsystem) + " m/s"
                               : "not used (speedsystem, speedsound or b is given)"));
    if (!c.speedsystem_auto)
        x.notes.push_back("constantsdef speedsystem " + g6(c.speedsystem) + " m/s" + given +
                          (c0_from_speedsystem ? "speedsound = coefsound speedsystem = " + g6(c.speedsound) + " m/s"
                                               : "not used (speedsound or b is given)"));
    if (!c.speedsound_auto)
        x.notes.push_back("constantsdef speedsound " + g6(c.speedsound) + " m/s" + given +
                          (c.b_auto ? "c0 = " + g6(c.cs0) + " m/s, B = c0^2 rhop0/gamma = " + g6(c.b) + " Pa"
                                    : "not used: b is given and c0 follows from it, as in DualSPHysics"));
    if (!c.b_auto)
        x.notes.push_back("constantsdef b " + g6(c.b) + " Pa" + given + "used; c0 = sqrt(gamma b/rhop0) = " +
                          g6(c.cs0) + " m/s");
    if (!c.h_auto) x.notes.push_back("constantsdef h " + g6(c.h) + " m" + given + "used (coefh/hdp not used)");
    if (!c.massfluid_auto)
        x.notes.push_back("constantsdef massfluid " + g6(c.massfluid) + " kg" + given + "used for every fluid particle");
    if (!c.massbound_auto)
        x.notes.push_back("constantsdef massbound " + g6(c.massbound) + " kg" + given +
                          "used for every fixed and moving boundary particle");
}

struct Group {
    ParticleType type;
    std::uint16_t mk;
    // Lattice indices, in lattice order: the points, then (lattice 2) the cells whose centre
    // is a particle, by their lowest corner (same column, for the density).
    std::vector<std::size_t> cells;
    std::size_t corners = 0;         // how many of cells are points
    std::size_t first = 0;           // first particle index
    Vec3 position(const Lattice& lat, std::size_t k) const {
        const Vec3 p = lat.position(cells[k]);
        return k < corners ? p : Vec3(p + lat.centre_offset());
    }
};

// Along periodic axes the walls continue across the periodic edges: the solids' images one
// period L away on either side join the union (every combination of periodic axes), so a
// wall particle at the edge points to the wall as in the middle of the domain, not to the
// solid's end face. A solid drawn to the last lattice column ends dp short of the period
// (the period is the lattice extent plus dp, set_domain): its images L − dp away close
// that gap, so that the solid and its image share a face instead of leaving a groove
// between their grown ends. With an increment (XPeriodicIncZ ...) the image one period
// up along a is also moved by minus the increment: the point x is the point
// x + L e_a - inc_a (a particle leaving at the upper edge comes back moved by inc_a).
void add_periodic_images(const CaseModel& m, std::vector<ShapePtr>& solids) {
    const int periodic[3] = {m.parameters.periodic_x, m.parameters.periodic_y, m.parameters.periodic_z};
    std::vector<Vec3> shifts{Vec3::Zero()};
    for (int a = 0; a < 3; ++a) {
        if (!periodic[a]) continue;
        const double period = m.domain.max[a] - m.domain.min[a];
        Vec3 inc = m.parameters.periodic_inc[std::size_t(a)];
        inc[a] = 0;
        const std::size_t n = shifts.size();
        for (std::size_t i = 0; i < n; ++i)
            for (double d : {-period, period, -(period - m.dp), period - m.dp}) {
                Vec3 t = shifts[i] - (d > 0 ? 1.0 : -1.0) * inc;
                t[a] += d;
                shifts.push_back(t);
            }
    }
    const std::size_t n = solids.size();
    for (std::size_t s = 1; s < shifts.size(); ++s)
        for (std::size_t i = 0; i < n; ++i) solids.push_back(make_shifted(solids[i], shifts[s]));
}

void compute_normals(CaseModel& m, const std::vector<Group>& groups, const Geometry& geo, GenStats& st) {
    auto t0 = std::chrono::steady_clock::now();
    ParticleArrays& p = m.particles;
    const bool planar = m.dim == 2;
    auto run = [&](const std::vector<const Group*>& gs) {
        std::vector<ShapePtr> solids;
        for (const Group* g : gs) {
            auto it = geo.wall_solids.find(g->mk);
            if (it != geo.wall_solids.end()) solids.insert(solids.end(), it->second.begin(), it->second.end());
        }
        if (solids.empty()) return;
        add_periodic_images(m, solids);
        const WallSurface ws(solids, 0.5 * m.dp, planar);
        for (const Group* g : gs) {
            const long n = static_cast<long>(g->cells.size());
#pragma omp parallel for schedule(dynamic, 4096)
            for (long k = 0; k < n; ++k) {
                const std::size_t i = g->first + static_cast<std::size_t>(k);
                Vec3 nv = ws.normal_at(p.position(i));
                if (planar) nv.y() = 0;
                for (int a = 0; a < 3; ++a) p.normal[3 * i + a] = static_cast<float>(nv[a]);
            }
        }
    };
    // All fixed walls form one surface; each moving or floating mk is its own body.
    std::vector<const Group*> fixed;
    for (const Group& g : groups)
        if (g.type == ParticleType::Fixed) fixed.push_back(&g);
    run(fixed);
    for (const Group& g : groups)
        if (g.type == ParticleType::Moving || g.type == ParticleType::Floating) run({&g});
    st.seconds_normals = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// rhopgradient 2: rho = rho0 (1 + rho0 g (z_top - z)/B)^(1/gamma), z_top the highest fluid
// particle of the particle's lattice column; 3: z_top the highest fluid particle overall;
// 0/1: rho0. Boundary particles start at rho0 (as GenCase).
void set_density(CaseModel& m, const Lattice& lat, const std::vector<Group>& groups) {
    const Constants& c = m.constants;
    ParticleArrays& p = m.particles;
    const auto& n = lat.dims();
    std::vector<double> ztop(static_cast<std::size_t>(n[0] * n[1]), -std::numeric_limits<double>::infinity());
    double zmax = -std::numeric_limits<double>::infinity();
    for (const Group& g : groups) {
        if (g.type != ParticleType::Fluid) continue;
        for (std::size_t idx : g.cells) {
            const auto a = lat.ijk(idx);
            const double z = lat.position(a[0], a[1], a[2]).z();
            double& t = ztop[static_cast<std::size_t>(a[1] * n[0] + a[0])];
            t = std::max(t, z);
            zmax = std::max(zmax, z);
        }
    }
    const double g = c.gravity.norm();
    for (const Group& gr : groups) {
        const long cnt = static_cast<long>(gr.cells.size());
#pragma omp parallel for schedule(static)
        for (long k = 0; k < cnt; ++k) {
            const std::size_t i = gr.first + static_cast<std::size_t>(k);
            double rho = c.rhop0;
            if (gr.type == ParticleType::Fluid && c.rhopgradient >= 2) {
                const auto a = lat.ijk(gr.cells[static_cast<std::size_t>(k)]);
                const double top = c.rhopgradient == 2 ? ztop[static_cast<std::size_t>(a[1] * n[0] + a[0])] : zmax;
                rho = c.rhop0 * std::pow(1 + c.rhop0 * g * (top - p.pos[3 * i + 2]) / c.b, 1 / c.gamma);
            }
            p.rho[i] = static_cast<float>(rho);
        }
    }
}

// Mass from rhopbody*count*dp^D or massbody; centre and inertia from the particles (each
// carrying mass/count) unless given: I = sum m_k (|r_k|^2 Id - r_k r_k^T), r_k = x_k - c.
const Group* group_of(const CaseModel& m, const std::vector<Group>& groups, int mkbound) {
    const std::uint16_t mk = static_cast<std::uint16_t>(m.mkboundfirst + mkbound);
    for (const Group& g : groups)
        if (g.mk == mk && !g.cells.empty()) return &g;
    return nullptr;
}

// A <floating> naming several mks ("51-68", "1-1000") makes a body of each mk that has
// particles; the others are dropped, and a list of which none has particles is an error.
void drop_empty_listed_floatings(CaseXml& x, CaseModel& m, const std::vector<Group>& groups) {
    std::map<const xml::Elem*, std::size_t> kept;
    std::vector<FloatingDecl> decls;
    std::vector<FloatingBody> bodies;
    for (std::size_t f = 0; f < x.floatings.size(); ++f) {
        const FloatingDecl& d = x.floatings[f];
        kept[d.elem] += 0;
        if (d.from_list && !group_of(m, groups, d.body.mkbound)) continue;
        ++kept[d.elem];
        decls.push_back(d);
        bodies.push_back(m.floatings[f]);
    }
    for (const auto& [elem, n] : kept)
        if (n == 0)
            xml::fail(x.ctx, elem, "none of the mks of mkbound=\"" + shown(xml::attr_str(elem, "mkbound")) +
                                       "\" has particles (nothing drawn with them)");
    x.floatings = std::move(decls);
    m.floatings = std::move(bodies);
}

void resolve_floatings(CaseXml& x, CaseModel& m, const std::vector<Group>& groups, const Geometry& geo) {
    ParticleArrays& p = m.particles;
    drop_empty_listed_floatings(x, m, groups);
    for (std::size_t f = 0; f < m.floatings.size(); ++f) {
        FloatingBody& b = m.floatings[f];
        const FloatingDecl& d = x.floatings[f];
        const std::uint16_t mk = static_cast<std::uint16_t>(m.mkboundfirst + b.mkbound);
        const Group* g = group_of(m, groups, b.mkbound);
        if (!g)
            xml::fail(x.ctx, d.elem, "floating mkbound " + std::to_string(b.mkbound) + " has no particles (nothing drawn with it)");
        const std::size_t n = g->cells.size();
        b.particle_count = n;
        b.mass = d.has_massbody ? d.massbody : b.rhopbody * static_cast<double>(n) * particle_volume(m, m.constants.lattice_bound);
        if (d.has_massbody) b.rhopbody = 0;
        const double mp = b.mass / static_cast<double>(n);
        if (!d.has_center) {
            Vec3 c = Vec3::Zero();
            for (std::size_t k = 0; k < n; ++k) c += p.position(g->first + k);
            b.center = c / static_cast<double>(n);
        }
        if (!d.has_inertia) {
            Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
            for (std::size_t k = 0; k < n; ++k) {
                const Vec3 r = p.position(g->first + k) - b.center;
                I += mp * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
            }
            b.inertia = I;
        }
        auto it = geo.body_shapes.find(mk);
        if (it != geo.body_shapes.end()) {
            b.shape = it->second.kind;
            b.box_size = it->second.size;
            b.box_center = it->second.center;
            b.box_rotation = it->second.rotation;
            b.mesh_file = it->second.mesh_file;
        }
        for (std::size_t k = 0; k < n; ++k) {
            const std::size_t i = g->first + k;
            p.mass[i] = static_cast<float>(mp);
            const Vec3 v = b.linvelini + b.angvelini.cross(p.position(i) - b.center);
            for (int a = 0; a < 3; ++a) p.vel[3 * i + a] = static_cast<float>(v[a]);
        }
    }
}

// simulationdomain, or the particle bounds grown by 2h (one kernel support) on each side.
// Along a periodic axis the bounds grow by dp/2, and "default" in simulationdomain means
// those grown bounds, as in DualSPHysics: the period is then the lattice extent plus one
// dp, so the particles keep their spacing across the periodic edge.
void set_domain(CaseXml& x, CaseModel& m, const Vec3& lo, const Vec3& hi) {
    const int periodic[3] = {m.parameters.periodic_x, m.parameters.periodic_y, m.parameters.periodic_z};
    for (int a = 0; a < 3; ++a) {
        const double ext = hi[a] - lo[a];
        const double margin = periodic[a] ? 0.5 * m.dp : 2 * m.constants.h;
        auto lim = [&](const DomainLimit& d, double base, double sgn) {
            if (!x.has_simdomain) return base + sgn * margin;
            if (periodic[a]) base += sgn * margin;
            if (!d.is_default) return d.value;
            return base + (d.percent ? d.value / 100 * ext : d.value);
        };
        m.domain.min[a] = lim(x.dom_min[a], lo[a], -1);
        m.domain.max[a] = lim(x.dom_max[a], hi[a], +1);
        if (m.dim == 2 && a == 1) m.domain.min[a] = m.domain.max[a] = m.pointmin.y();
    }
}
}  // namespace

void build_particles(CaseXml& x, CaseModel& m, const Lattice& lat, const Geometry& geo, GenStats& st) {
    // Type of every absolute mk.
    std::vector<ParticleType> type_of(65536, ParticleType::Fluid);
    for (int v = 0; v < x.boundcount; ++v) type_of[m.mkboundfirst + v] = bound_type(m, v);
    std::map<std::pair<int, int>, Group> by_key;  // (type, mk), ordered as DualSPHysics
    double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
    for (std::size_t idx = 0; idx < lat.size(); ++idx) {
        if (lat.kind[idx] == Cell::Void) continue;
        const std::uint16_t mk = lat.mk[idx];
        const ParticleType t = lat.kind[idx] == Cell::Fluid ? ParticleType::Fluid : type_of[mk];
        Group& g = by_key[{static_cast<int>(t), mk}];
        g.type = t;
        g.mk = mk;
        g.cells.push_back(idx);
        if (t == ParticleType::Fluid) {
            const double z = lat.position(idx).z();
            zmin = std::min(zmin, z);
            zmax = std::max(zmax, z);
        }
    }
    // Lattice 2 (body-centred): the centres of the cells inside one drawn region.
    for (auto& [key, g] : by_key) g.corners = g.cells.size();
    const Constants& cst = m.constants;
    for (const Cell kind : {Cell::Bound, Cell::Fluid}) {
        if ((kind == Cell::Bound ? cst.lattice_bound : cst.lattice_fluid) != 2) continue;
        const std::vector<std::size_t> centred = lat.centred_cells(kind);
        for (std::size_t idx : centred) {
            const std::uint16_t mk = lat.mk[idx];
            const ParticleType t = kind == Cell::Fluid ? ParticleType::Fluid : type_of[mk];
            by_key[{static_cast<int>(t), mk}].cells.push_back(idx);
        }
        const char* what = kind == Cell::Fluid ? "fluid" : "bound";
        x.notes.push_back(std::string("constantsdef lattice ") + what + "=\"2\" (body-centred): " +
                          std::to_string(centred.size()) + " " + (kind == Cell::Fluid ? "fluid" : "boundary") +
                          " particles added at the centres of the lattice cells whose corners are all one drawn region; "
                          "each particle carries rhop0 dp^D/2");
    }
    std::vector<Group> groups;
    std::size_t n = 0;
    for (auto& [key, g] : by_key) {
        g.first = n;
        n += g.cells.size();
        groups.push_back(std::move(g));
    }
    if (n == 0) throw InputError(x.ctx.file, x.mainlist->GetLineNum(), "mainlist", "the case has no particles");
    if (n > std::numeric_limits<std::uint32_t>::max()) throw RunError("more than 2^32 particles");
    resolve_constants(x, m, zmin, zmax, zmax >= zmin);

    ParticleArrays& p = m.particles;
    p.id.resize(n);
    p.pos.resize(3 * n);
    p.vel.assign(3 * n, 0.f);
    p.rho.resize(n);
    p.mass.resize(n);
    p.type.resize(n);
    p.mk.resize(n);
    p.normal.assign(3 * n, 0.f);
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const Group& g : groups) {
        const float mass = static_cast<float>(g.type == ParticleType::Fluid ? m.constants.massfluid : m.constants.massbound);
        for (std::size_t k = 0; k < g.cells.size(); ++k) {
            const std::size_t i = g.first + k;
            const Vec3 pos = g.position(lat, k);
            p.id[i] = static_cast<std::uint32_t>(i);
            for (int a = 0; a < 3; ++a) p.pos[3 * i + a] = pos[a];
            p.mass[i] = mass;
            p.type[i] = g.type;
            p.mk[i] = g.mk;
            lo = lo.cwiseMin(pos);
            hi = hi.cwiseMax(pos);
        }
        MkInfo info;
        info.mk = g.mk;
        info.type = g.type;
        info.mkvalue = g.type == ParticleType::Fluid ? g.mk - m.mkfluidfirst : g.mk - m.mkboundfirst;
        info.count = g.cells.size();
        m.mks.push_back(info);
    }
    // casedef/initials, before the densities and normals that depend on the positions.
    if (!x.initials.empty()) {
        apply_initials(x, m, x.initials, false);
        lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
        for (std::size_t i = 0; i < n; ++i) lo = lo.cwiseMin(p.position(i)), hi = hi.cwiseMax(p.position(i));
    }
    st.particles_min = lo;
    st.particles_max = hi;
    set_density(m, lat, groups);
    if (!x.initials.empty()) apply_initials(x, m, x.initials, true);   // density initials
    set_domain(x, m, lo, hi);   // before the normals: a periodic period is the domain's extent
    compute_normals(m, groups, geo, st);
    resolve_floatings(x, m, groups, geo);
    m.solids = geo.solids;
    // Every mkbound used by a motion, wavemaker, force gauge or contact setting should exist.
    auto bound_mk = [&](int v) -> const MkInfo* {
        for (const auto& i : m.mks)
            if (i.type != ParticleType::Fluid && i.mkvalue == v) return &i;
        return nullptr;
    };
    for (const auto& g : m.motions)
        if (!bound_mk(g.ref)) x.warnings.push_back("motion ref " + std::to_string(g.ref) + " moves no particles");
    for (int mb : m.wavemaker_mkbounds())
        if (!bound_mk(mb))
            throw InputError(x.ctx.file, 0, "wavepaddles", "piston mkbound " + std::to_string(mb) + " has no particles");
    // A force gauge measures fixed or moving particles; a floating body's force is in
    // out/floating.csv already.
    for (const auto& [index, target] : x.force_targets) {
        const int mb = m.gauges[index].mkbound;
        const MkInfo* info = bound_mk(mb);
        if (!info) xml::fail(x.ctx, target, "mkbound " + std::to_string(mb) + " has no particles (expected the mkbound of a fixed or moving solid)");
        if (info->type == ParticleType::Floating)
            xml::fail(x.ctx, target, "mkbound " + std::to_string(mb) + " is a floating body, whose fluid force Surge writes to out/floating.csv (expected a fixed or moving solid)");
    }
}

}  // namespace surge::gencase
