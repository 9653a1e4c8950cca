#include "initials.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace surge::gencase {
using namespace xml;

namespace {
void read_onlypos(CaseXml& x, const Elem* e, InitialOp& op) {
    const Elem* o = child(e, "onlypos");
    if (!o || !attr_bool(x.ctx, o, "active", true)) return;
    for_children(x.ctx, o, {"posmin", "posmax"}, [&](const Elem* k) {
        if (std::string(k->Name()) == "posmin") op.posmin = attr_vec3(x.ctx, k, op.posmin);
        else op.posmax = attr_vec3(x.ctx, k, op.posmax);
    });
}

// mkfluid="..." or mkbound="..." (a list, as in DualSPHysics' range filters; absent: all).
void read_mks(CaseXml& x, const Elem* e, InitialOp& op, bool bound_allowed) {
    const bool f = has_attr(e, "mkfluid"), b = has_attr(e, "mkbound");
    if (f && b) fail(x.ctx, e, "give mkfluid or mkbound, not both");
    if (b && !bound_allowed) fail(x.ctx, e, "applies to fluid only (mkfluid)");
    op.fluid = !b;
    if (f || b)
        op.mks = parse_mk_list(x, e, attr_str(e, b ? "mkbound" : "mkfluid"), b ? x.boundcount : x.fluidcount);
}

void read_velocity(CaseXml& x, const Elem* e, InitialOp& op) {
    op.kind = InitialOp::Kind::Velocity;
    at_most_once(x.ctx, e, {"onlypos", "direction", "velocity", "velocity2", "velocity3"});
    const Elem* prof = nullptr;
    for_children(x.ctx, e, {"onlypos", "direction", "velocity", "velocity2", "velocity3"}, [&](const Elem* k) {
        const std::string n = k->Name();
        if (n == "direction") {
            op.dir = req_vec3(x.ctx, k);
            if (op.dir.norm() == 0) fail(x.ctx, k, "direction is zero");
            op.dir.normalize();
        } else if (n != "onlypos") {
            if (prof) fail(x.ctx, k, "several velocity profiles in one <velocity> (give one of velocity, velocity2, velocity3)");
            prof = k;
        }
    });
    if (!prof) {
        op.profile = 0;
        op.vec = attr_vec3(x.ctx, e);
        return;
    }
    if (has_attr(e, "x") || has_attr(e, "y") || has_attr(e, "z"))
        fail(x.ctx, e, "give a velocity vector (x, y, z) or a profile along <direction>, not both");
    const std::string n = prof->Name();
    const double v1 = req_double(x.ctx, prof, "v");
    if (n == "velocity") {
        op.profile = 1;
        op.c = v1;
    } else if (n == "velocity2") {
        op.profile = 2;
        const double v2 = req_double(x.ctx, prof, "v2"), z1 = req_double(x.ctx, prof, "z"), z2 = req_double(x.ctx, prof, "z2");
        if (z1 == z2) fail(x.ctx, prof, "z and z2 must differ");
        op.b = (v2 - v1) / (z2 - z1);
        op.c = v1 - op.b * z1;
    } else {
        op.profile = 3;
        const double v2 = req_double(x.ctx, prof, "v2"), v3 = req_double(x.ctx, prof, "v3");
        const double z1 = req_double(x.ctx, prof, "z"), z2 = req_double(x.ctx, prof, "z2"), z3 = req_double(x.ctx, prof, "z3");
        if (z1 == z2 || z2 == z3 || z1 == z3) fail(x.ctx, prof, "z, z2 and z3 must differ");
        // Lagrange form of the parabola through the three points, expanded.
        const double d1 = v1 / ((z1 - z2) * (z1 - z3)), d2 = v2 / ((z2 - z1) * (z2 - z3)), d3 = v3 / ((z3 - z1) * (z3 - z2));
        op.a = d1 + d2 + d3;
        op.b = -(d1 * (z2 + z3) + d2 * (z1 + z3) + d3 * (z1 + z2));
        op.c = d1 * z2 * z3 + d2 * z1 * z3 + d3 * z1 * z2;
    }
}

void read_moverandom(CaseXml& x, const Elem* e, InitialOp& op) {
    op.kind = InitialOp::Kind::MoveRandom;
    for_children(x.ctx, e, {"onlypos"}, [](const Elem*) {});
    const int seed = attr_int(x.ctx, e, "randomseed", 0);
    if (seed < 0) fail(x.ctx, e, "randomseed must be >= 0");
    op.seed = static_cast<unsigned>(seed);
    if (has_attr(e, "dpxyz")) {
        if (has_attr(e, "dpx") || has_attr(e, "dpy") || has_attr(e, "dpz")) fail(x.ctx, e, "give dpxyz or dpx/dpy/dpz, not both");
        op.d = Vec3::Constant(req_double(x.ctx, e, "dpxyz"));
    } else {
        op.d = {attr_double(x.ctx, e, "dpx", 0), attr_double(x.ctx, e, "dpy", 0), attr_double(x.ctx, e, "dpz", 0)};
    }
    if (op.d.minCoeff() < 0) fail(x.ctx, e, "displacements (dpxyz, dpx, dpy, dpz) must be non-negative");
    if (op.d.maxCoeff() == 0) fail(x.ctx, e, "missing dpxyz (or dpx, dpy, dpz): the largest displacement in m");
}

// <densitygradient mkfluid><pos1 x y z rhop/><pos2 x y z rhop/></densitygradient>
void read_densitygradient(CaseXml& x, const Elem* e, InitialOp& op) {
    op.kind = InitialOp::Kind::DensityGradient;
    at_most_once(x.ctx, e, {"onlypos", "pos1", "pos2"});
    for_children(x.ctx, e, {"onlypos", "pos1", "pos2"}, [](const Elem*) {});
    const Elem* p1 = req_child(x.ctx, e, "pos1");
    const Elem* p2 = req_child(x.ctx, e, "pos2");
    op.pos1 = req_vec3(x.ctx, p1);
    op.pos2 = req_vec3(x.ctx, p2);
    op.rho1 = req_double(x.ctx, p1, "rhop");
    op.rho2 = req_double(x.ctx, p2, "rhop");
    if (!(op.rho1 > 0)) fail(x.ctx, p1, "rhop must be positive (kg/m^3)");
    if (!(op.rho2 > 0)) fail(x.ctx, p2, "rhop must be positive (kg/m^3)");
    if ((op.pos2 - op.pos1).norm() == 0) fail(x.ctx, p2, "pos2 is the same point as pos1 (expected the other end of the gradient)");
}

// <densitydepth mkfluid> with optional <posswl/>, <gravity/>, <rhop0 value/>, <gamma value/>,
// <b value/>.
void read_densitydepth(CaseXml& x, const Elem* e, InitialOp& op) {
    op.kind = InitialOp::Kind::DensityDepth;
    const std::initializer_list<const char*> kids = {"onlypos", "posswl", "gravity", "rhop0", "gamma", "b"};
    at_most_once(x.ctx, e, kids);
    for_children(x.ctx, e, kids, [&](const Elem* k) {
        const std::string n = k->Name();
        if (n == "posswl") { op.posswl = req_vec3(x.ctx, k); op.has_swl = true; }
        else if (n == "gravity") {
            op.gravity = req_vec3(x.ctx, k);
            op.has_gravity = true;
            if (op.gravity.norm() == 0) fail(x.ctx, k, "gravity is zero (expected the acceleration that sets the depth's direction)");
        } else if (n == "rhop0") {
            op.rhop0 = value_of(x.ctx, k);
            op.has_rhop0 = true;
            if (!(op.rhop0 > 0)) fail(x.ctx, k, "rhop0 must be positive (kg/m^3)");
        } else if (n == "gamma") {
            op.gamma = value_of(x.ctx, k);
            op.has_gamma = true;
            if (!(op.gamma > 0)) fail(x.ctx, k, "gamma must be positive");
        } else if (n == "b") {
            op.b_eos = value_of(x.ctx, k);
            op.has_b = true;
            if (!(op.b_eos > 0)) fail(x.ctx, k, "b must be positive (Pa)");
        }
    });
}

std::string g4(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}
}  // namespace

void read_initials(CaseXml& x, const Elem* e, std::vector<InitialOp>& ops) {
    if (!attr_bool(x.ctx, e, "active", true)) return;
    // The other initials of GenCase are refused by the table (xml_schema.cpp) with its reason.
    for_children(x.ctx, e, {"velocity", "moverandom", "move", "densityuniform", "densitygradient", "densitydepth"},
                 [&](const Elem* k) {
        const std::string n = k->Name();
        if (!attr_bool(x.ctx, k, "active", true)) return;
        InitialOp op;
        op.elem = k;
        if (n == "move" && has_attr(k, "mkbound"))
            fail(x.ctx, k, "move of boundary particles is not supported: Surge's normals and collision shapes come "
                           "from the drawn solids (expected mkfluid; move a solid with <move> before drawing it)");
        read_mks(x, k, op, n == "moverandom");
        read_onlypos(x, k, op);
        if (n == "velocity") read_velocity(x, k, op);
        else if (n == "moverandom") read_moverandom(x, k, op);
        else if (n == "densitygradient") read_densitygradient(x, k, op);
        else if (n == "densitydepth") read_densitydepth(x, k, op);
        else if (n == "move") {
            op.kind = InitialOp::Kind::Move;
            for_children(x.ctx, k, {"onlypos"}, [](const Elem*) {});
            op.shift = attr_vec3(x.ctx, k);
        } else {
            op.kind = InitialOp::Kind::Density;
            for_children(x.ctx, k, {"onlypos"}, [](const Elem*) {});
            op.rho = req_double(x.ctx, k, "rhop");
            if (!(op.rho > 0)) fail(x.ctx, k, "rhop must be positive (kg/m^3)");
        }
        ops.push_back(op);
    });
}

void read_initialize(CaseXml& x, const Elem* e, std::vector<InitialOp>& ops) {
    if (!attr_bool(x.ctx, e, "active", true)) return;
    for_children(x.ctx, e,
                 {"fluidvelocity", "boundnormal_set", "boundnormal_plane", "boundnormal_sphere", "boundnormal_cylinder"},
                 [&](const Elem* k) {
        if (!attr_bool(x.ctx, k, "active", true)) return;
        if (std::string(k->Name()) == "fluidvelocity") {   // the format of initials' <velocity>
            InitialOp op;
            op.elem = k;
            read_mks(x, k, op, false);
            read_onlypos(x, k, op);
            read_velocity(x, k, op);
            ops.push_back(op);
            return;
        }
        std::string what = "initialize <" + std::string(k->Name());
        if (has_attr(k, "mkbound")) what += " mkbound=\"" + shown(attr_str(k, "mkbound"), 40) + "\"";
        x.notes.push_back(what + "> (line " + std::to_string(k->GetLineNum()) +
                          "): not applied: Surge computes every boundary particle's normal from the drawn solids");
    });
}

namespace {
bool sets_density(const InitialOp& op) {
    return op.kind == InitialOp::Kind::Density || op.kind == InitialOp::Kind::DensityGradient ||
           op.kind == InitialOp::Kind::DensityDepth;
}

// densitydepth's law, with the case's constants where the element gives none:
//     rho = rhop0 (1 + rhop0 |g| depth / b)^(1/gamma),   depth = (r - r_swl) . g / |g|,
// Tait's equation of state in hydrostatic balance (as rhopgradient, build_particles.cpp).
struct DepthLaw {
    Vec3 down{0, 0, -1};
    double g = 9.81, rhop0 = 1000, gamma = 7, b = 0, swl = 0;   // swl: down . r_swl
    double rho(const Vec3& r) const { return rhop0 * std::pow(1 + rhop0 * g * (down.dot(r) - swl) / b, 1 / gamma); }
};

DepthLaw depth_law(const InitialOp& op, const Constants& c) {
    DepthLaw law;
    const Vec3 g = op.has_gravity ? op.gravity : c.gravity;
    law.g = g.norm();
    if (law.g > 0) law.down = g / law.g;
    law.rhop0 = op.has_rhop0 ? op.rhop0 : c.rhop0;
    law.gamma = op.has_gamma ? op.gamma : c.gamma;
    law.b = op.has_b ? op.b_eos : c.b;
    law.swl = law.down.dot(op.posswl);
    return law;
}
}  // namespace

void apply_initials(CaseXml& x, CaseModel& m, std::vector<InitialOp>& ops, bool densities) {
    ParticleArrays& p = m.particles;
    for (InitialOp& op : ops) {
        if (sets_density(op) != densities) continue;
        if (op.kind == InitialOp::Kind::Move && m.dim == 2 && op.shift.y() != 0)
            fail(x.ctx, op.elem, "a 2-D case cannot move particles out of its plane (expected y=\"0\")");
        // Selected: fluid or boundary, mk in the list, position within onlypos.
        std::vector<bool> mk_on(65536, op.mks.empty());
        const int first = op.fluid ? m.mkfluidfirst : m.mkboundfirst;
        for (int v : op.mks) mk_on[static_cast<std::size_t>(first + v)] = true;
        auto selected = [&](std::size_t i) {
            if ((p.type[i] == ParticleType::Fluid) != op.fluid || !mk_on[p.mk[i]]) return false;
            const Vec3 r = p.position(i);
            return !(r.array() < op.posmin.array()).any() && !(r.array() > op.posmax.array()).any();
        };
        DepthLaw law;
        if (op.kind == InitialOp::Kind::DensityDepth) {
            law = depth_law(op, m.constants);
            if (!(law.g > 0)) fail(x.ctx, op.elem, "gravity is zero: the depth has no direction (give <gravity>)");
            if (!op.has_swl) {
                // The still-water level at the highest selected particle (as rhopgradient 3).
                law.swl = std::numeric_limits<double>::infinity();
                for (std::size_t i = 0; i < p.size(); ++i)
                    if (selected(i)) law.swl = std::min(law.swl, law.down.dot(p.position(i)));
            }
        }
        const Vec3 grad = (op.pos2 - op.pos1) / (op.pos2 - op.pos1).squaredNorm();
        std::mt19937 gen(op.seed);
        auto uniform = [&] { return 2.0 * (static_cast<double>(gen()) / 4294967295.0) - 1.0; };  // [-1, 1], same on every platform
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (!selected(i)) continue;
            const Vec3 r = p.position(i);
            ++op.applied;
            if (op.kind == InitialOp::Kind::Velocity) {
                const double z = r.z();
                const Vec3 v = op.profile == 0 ? op.vec : (op.a * z * z + op.b * z + op.c) * op.dir;
                for (int a = 0; a < 3; ++a) p.vel[3 * i + a] = static_cast<float>(v[a]);
            } else if (op.kind == InitialOp::Kind::Move) {
                for (int a = 0; a < 3; ++a) p.pos[3 * i + a] += op.shift[a];
            } else if (op.kind == InitialOp::Kind::Density) {
                p.rho[i] = static_cast<float>(op.rho);
            } else if (op.kind == InitialOp::Kind::DensityGradient) {
                // Linear along pos1 -> pos2 and extrapolated past them, as the velocity profiles.
                p.rho[i] = static_cast<float>(op.rho1 + (op.rho2 - op.rho1) * (r - op.pos1).dot(grad));
            } else if (op.kind == InitialOp::Kind::DensityDepth) {
                p.rho[i] = static_cast<float>(law.rho(r));
            } else {
                for (int a = 0; a < 3; ++a) {
                    const double u = uniform();  // drawn for every axis: the sequence does not depend on dim
                    if (m.dim == 2 && a == 1) continue;
                    p.pos[3 * i + a] += op.d[a] * u;
                }
            }
            if (sets_density(op) && !(p.rho[i] > 0))
                fail(x.ctx, op.elem, "gives a density that is not positive at (" + g4(r.x()) + ", " + g4(r.y()) + ", " + g4(r.z()) + ")");
        }
        if (op.applied == 0)
            fail(x.ctx, op.elem, "selects no particle (check mkfluid/mkbound and onlypos)");
        std::string what;
        if (op.kind == InitialOp::Kind::Velocity) what = "initial velocity set";
        else if (op.kind == InitialOp::Kind::Move)
            what = "moved by (" + g4(op.shift.x()) + ", " + g4(op.shift.y()) + ", " + g4(op.shift.z()) + ") m";
        else if (op.kind == InitialOp::Kind::Density) what = "density set to " + g4(op.rho) + " kg/m^3";
        else if (op.kind == InitialOp::Kind::DensityGradient)
            what = "density from " + g4(op.rho1) + " to " + g4(op.rho2) + " kg/m^3 along (" + g4(op.pos1.x()) + ", " +
                   g4(op.pos1.y()) + ", " + g4(op.pos1.z()) + ") -> (" + g4(op.pos2.x()) + ", " + g4(op.pos2.y()) + ", " +
                   g4(op.pos2.z()) + ")";
        else if (op.kind == InitialOp::Kind::DensityDepth)
            what = "hydrostatic density below the still water " + g4(-law.swl) + " m up (rhop0 " + g4(law.rhop0) +
                   ", gamma " + g4(law.gamma) + ", b " + g4(law.b) + ")";
        else
            what = "moved at random by up to (" + g4(op.d.x()) + ", " + (m.dim == 2 ? "0" : g4(op.d.y())) + ", " +
                   g4(op.d.z()) + ") m";
        const std::string section = op.elem->Parent()->ToElement()->Name();   // initials or initialize
        x.notes.push_back(section + " <" + op.elem->Name() + "> (line " + std::to_string(op.elem->GetLineNum()) +
                          "): " + what + " for " + std::to_string(op.applied) + " particles");
    }
}

}  // namespace surge::gencase
