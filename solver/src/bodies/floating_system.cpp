// FloatingSystem: the case's floating bodies on one ODE world (floating_system.hpp).
#include "surge/solver/bodies/floating_system.hpp"

#include "surge/core/errors.hpp"
#include "surge/solver/bodies/floating_geometry.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace surge::solver {

namespace {
std::string body_name(const FloatingBody& b) {
    return "casedef/floatings floating mkbound=" + std::to_string(b.mkbound);
}

const MkInfo* mk_info(const CaseModel& m, int mk) {
    for (const MkInfo& i : m.mks)
        if (i.mk == mk) return &i;
    return nullptr;
}

ContactMaterial material_from(double kfric, double sfric, double restitution) {
    ContactMaterial c;  // not given: RigidWorld's defaults (kfric 0.6, no bounce)
    if (kfric >= 0) c.kfric = kfric;
    c.sfric = sfric;    // < 0: same as kfric
    if (restitution >= 0) c.restitution = restitution;
    return c;
}
}  // namespace

ContactSettingsOde contact_settings_of(const CaseModel& model) {
    ContactSettingsOde s;
    // execution/special/chrono distancedp: overlap allowed before contacts push back.
    s.allowed_overlap = model.contact.distancedp * model.dp;
    s.collide = model.contact.collisions;
    return s;
}

ContactMaterial fixed_material_of(const CaseModel& model, int mk) {
    const MkInfo* info = mk_info(model, mk);
    const int mkbound = info ? info->mkvalue : mk - model.mkboundfirst;
    for (const auto& m : model.contact.materials)
        if (m.mkbound == mkbound) return material_from(m.kfric, m.sfric, m.restitution);
    return material_from(-1, -1, -1);
}

RigidBodySpec body_spec_of(const CaseModel& model, const FloatingBody& b) {
    const int mk = absolute_mkbound(model, b.mkbound);
    RigidBodySpec s;
    s.mass = b.mass;
    s.inertia = b.inertia;
    s.center = b.center;
    s.linear_velocity = b.linvelini;
    s.angular_velocity = b.angvelini;
    s.translation_dof = b.translation_dof;
    s.rotation_dof = b.rotation_dof;
    if (model.dim == 2) {  // the x-z plane: no y translation, rotation about y only
        s.translation_dof.y() = 0;
        s.rotation_dof.x() = 0;
        s.rotation_dof.z() = 0;
        s.linear_velocity.y() = 0;
        s.angular_velocity.x() = s.angular_velocity.z() = 0;
    }
    const double r = 0.5 * model.dp;  // real surface: dp/2 beyond the outer particles
    const SolidGeometry* solid = nullptr;
    for (const SolidGeometry& g : model.solids) {
        if (g.mk != mk) continue;
        if (solid)
            throw RunError(body_name(b) + ": drawn from more than one solid; a floating body "
                           "needs one box or one closed mesh as its collision shape");
        solid = &g;
    }
    if (solid) {
        s.shape = collision_shape(*solid, r);
    } else if (b.shape == "box" && b.box_size.minCoeff() > 0) {
        SolidGeometry g;
        g.mk = mk;
        g.center = b.box_center;
        g.size = b.box_size;
        g.rotation = b.box_rotation;
        s.shape = grown_box(g, r);
    } else {
        throw RunError(body_name(b) + ": no collision shape (no solid recorded for mk " +
                       std::to_string(mk) + "; regenerate the case with this gencase)");
    }
    if (model.dim == 2 && s.shape.kind == CollisionGeometry::Kind::Box &&
        std::fabs(std::fabs(s.shape.rotation(1, 1)) - 1) < 1e-12)
        // 2-D: keep the body's y extent strictly inside the fixed geometry's (grown by dp/2
        // in y too), so that its end faces never touch the end caps of a prism or mesh.
        s.shape.size.y() -= 2 * r;
    s.material = material_from(b.kfric, b.sfric, b.restitution);
    return s;
}

FloatingSystem::FloatingSystem(const CaseModel& model) {
    world_ = std::make_unique<RigidWorld>(model.constants.gravity, contact_settings_of(model));
    ft_pause_ = model.parameters.ft_pause;
    planar_ = model.dim == 2;
    std::vector<int> floating_mks;
    for (const FloatingBody& b : model.floatings) floating_mks.push_back(absolute_mkbound(model, b.mkbound));
    // Fixed geometry: every solid of a Fixed mk. Moving boundaries (pistons, imposed
    // motions) are not in the ODE world: bodies do not collide with them.
    for (const SolidGeometry& g : model.solids) {
        const MkInfo* info = mk_info(model, g.mk);
        if (!info || info->type != ParticleType::Fixed) continue;
        world_->add_fixed(collision_shape(g, 0.5 * model.dp), fixed_material_of(model, g.mk));
    }
    for (const FloatingBody& b : model.floatings) {
        if (!(b.mass > 0)) throw RunError(body_name(b) + ": mass must be positive");
        for (const auto& [name, list] : {std::pair<const char*, const VectorSeries*>{"linearvel", &b.linearvel},
                                         {"angularvel", &b.angularvel}, {"linearforce", &b.linearforce},
                                         {"angularforce", &b.angularforce}})
            if (list->time.size() != list->value.size() || !std::is_sorted(list->time.begin(), list->time.end()))
                throw RunError(body_name(b) + " " + name + ": " + std::to_string(list->time.size()) + " times for " +
                               std::to_string(list->value.size()) +
                               " values, or times that go back (regenerate the case with this gencase)");
        const RigidBodySpec spec = body_spec_of(model, b);
        const int index = world_->add_body(spec);
        Body body;
        body.mk = absolute_mkbound(model, b.mkbound);
        body.mkbound = b.mkbound;
        body.mass = b.mass;
        body.center0 = b.center;
        body.translation_dof = spec.translation_dof;
        body.rotation_dof = spec.rotation_dof;
        body.linearvel = b.linearvel;
        body.angularvel = b.angularvel;
        body.linearforce = b.linearforce;
        body.angularforce = b.angularforce;
        bodies_.push_back(body);
        mks_.push_back(body.mk);
        (void)index;
    }
    // Links (execution/special/chrono link_*) between the bodies as they start.
    for (const BodyLink& l : model.links) {
        auto index = [&](int mkbound) {
            if (mkbound < 0) return -1;
            const int i = body_of_mk(absolute_mkbound(model, mkbound));
            if (i < 0)
                throw RunError("execution/special/chrono " + l.name + ": mkbound " + std::to_string(mkbound) +
                               " is not a floating body");
            return i;
        };
        world_->add_link(l, index(l.mkbound1), index(l.mkbound2));
    }
    force_.assign(bodies_.size(), Vec3::Zero());
    torque_.assign(bodies_.size(), Vec3::Zero());
    begin_step();
}

int FloatingSystem::body_of_mk(int mk) const {
    for (std::size_t i = 0; i < bodies_.size(); ++i)
        if (bodies_[i].mk == mk) return int(i);
    return -1;
}

void FloatingSystem::begin_step() {
    start_.resize(bodies_.size());
    for (std::size_t i = 0; i < bodies_.size(); ++i) start_[i] = world_->state(int(i));
}

void FloatingSystem::advance(double t, double h, const std::vector<Vec3>& force,
                             const std::vector<Vec3>& torque) {
    force_ = force;
    torque_ = torque;
    force_.resize(bodies_.size(), Vec3::Zero());
    torque_.resize(bodies_.size(), Vec3::Zero());
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
        BodyState s = start_[i];
        if (t < ft_pause_) {  // held: at rest where they are, no contact forces
            s.linear_velocity.setZero();
            s.angular_velocity.setZero();
            s.contact_force.setZero();
            s.contact_torque.setZero();
        }
        world_->set_state(int(i), s);
    }
    if (t < ft_pause_) return;
    std::vector<Vec3> f = force_, tq = torque_;   // force_, torque_ stay the fluid's (floating.csv)
    add_external(t, f, tq);
    world_->step(h, f, tq);
    impose_velocities(t, h);
    if (!planar_) return;
    // 2-D: the motors hold y, w_x, w_z to within ODE's constraint compliance (~1e-9);
    // project them back exactly so the body stays in its plane over 1e5 steps.
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
        BodyState s = world_->state(int(i));
        s.center.y() = bodies_[i].center0.y();
        s.linear_velocity.y() = 0;
        s.angular_velocity.x() = s.angular_velocity.z() = 0;
        s.orientation = Eigen::Quaterniond(s.orientation.w(), 0, s.orientation.y(), 0).normalized();
        world_->set_state(int(i), s);
    }
}

namespace {
// A list's value at t with its "none" components as 0 (no force there).
Vec3 given_or_zero(const VectorSeries& s, double t) {
    Vec3 v = s.at(t);
    for (int c = 0; c < 3; ++c)
        if (std::isnan(v[c])) v[c] = 0;
    return v;
}
}  // namespace

void FloatingSystem::add_external(double t, std::vector<Vec3>& force, std::vector<Vec3>& torque) const {
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
        if (!bodies_[i].linearforce.empty()) force[i] += given_or_zero(bodies_[i].linearforce, t);
        if (!bodies_[i].angularforce.empty()) torque[i] += given_or_zero(bodies_[i].angularforce, t);
    }
}

void FloatingSystem::impose_velocities(double t, double h) {
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
        const Body& b = bodies_[i];
        if (b.linearvel.empty() && b.angularvel.empty()) continue;
        BodyState s = world_->state(int(i));
        const BodyState& s0 = start_[i];
        // A component held by translationDOF/rotationDOF stays held, as in DualSPHysics,
        // where the constraints are applied after the imposed velocity.
        if (!b.linearvel.empty()) {
            const Vec3 v = b.linearvel.at(t);
            for (int c = 0; c < 3; ++c) {
                if (std::isnan(v[c]) || b.translation_dof[c] == 0) continue;
                s.linear_velocity[c] = v[c];
                s.center[c] = s0.center[c] + h * v[c];
            }
        }
        if (!b.angularvel.empty()) {
            const Vec3 w = b.angularvel.at(t);
            bool given = false;
            for (int c = 0; c < 3; ++c) {
                if (std::isnan(w[c]) || b.rotation_dof[c] == 0) continue;
                s.angular_velocity[c] = w[c];
                given = true;
            }
            if (given) {  // the turn over h at the body's new angular velocity, from t
                const Vec3 turn = h * s.angular_velocity;
                const double angle = turn.norm();
                s.orientation = angle > 0 ? (Eigen::Quaterniond(Eigen::AngleAxisd(angle, turn / angle)) * s0.orientation).normalized()
                                          : s0.orientation;
            }
        }
        world_->set_state(int(i), s);
    }
}

RigidPose FloatingSystem::pose(int body) const {
    // r = c + R (r0 - c0)  =>  rot = R, trans = c - R c0;  v(x) = v_c + w x (x - c).
    const BodyState s = world_->state(body);
    RigidPose p;
    p.rot = s.orientation.normalized().toRotationMatrix();
    p.trans = s.center - p.rot * bodies_[std::size_t(body)].center0;
    p.ang_vel = s.angular_velocity;
    p.lin_vel = s.linear_velocity - s.angular_velocity.cross(s.center);
    return p;
}

std::vector<FloatingRecord> FloatingSystem::records() const {
    std::vector<FloatingRecord> out;
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
        const BodyState s = world_->state(int(i));
        FloatingRecord r;
        r.mk = bodies_[i].mk;
        r.mkbound = bodies_[i].mkbound;
        r.mass = bodies_[i].mass;
        r.center = s.center;
        r.lin_vel = s.linear_velocity;
        r.ang_vel = s.angular_velocity;
        r.orientation = s.orientation;
        r.fluid_force = force_[i];
        r.fluid_torque = torque_[i];
        r.contact_force = s.contact_force;
        r.contact_torque = s.contact_torque;
        out.push_back(r);
    }
    return out;
}

namespace {
constexpr std::size_t kPerBody = 25;
void put(std::vector<double>& v, const Vec3& x) { v.insert(v.end(), {x.x(), x.y(), x.z()}); }
Vec3 get(const double*& p) {
    const Vec3 x(p[0], p[1], p[2]);
    p += 3;
    return x;
}
}  // namespace

std::vector<double> FloatingSystem::save() const {
    std::vector<double> v;
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
        const BodyState s = world_->state(int(i));
        put(v, s.center);
        v.insert(v.end(), {s.orientation.w(), s.orientation.x(), s.orientation.y(), s.orientation.z()});
        put(v, s.linear_velocity);
        put(v, s.angular_velocity);
        put(v, s.contact_force);
        put(v, s.contact_torque);
        put(v, force_[i]);
        put(v, torque_[i]);
    }
    return v;
}

void FloatingSystem::load(const std::vector<double>& v) {
    if (v.size() != kPerBody * bodies_.size())
        throw RunError("restart: floating body state has " + std::to_string(v.size()) +
                       " values, expected " + std::to_string(kPerBody * bodies_.size()));
    const double* p = v.data();
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
        BodyState s;
        s.center = get(p);
        s.orientation = Eigen::Quaterniond(p[0], p[1], p[2], p[3]);
        p += 4;
        s.linear_velocity = get(p);
        s.angular_velocity = get(p);
        s.contact_force = get(p);
        s.contact_torque = get(p);
        force_[i] = get(p);
        torque_[i] = get(p);
        // start_ keeps the saved values bit for bit (ODE renormalises a quaternion it is
        // given): the next advance() starts from exactly what the uninterrupted run had.
        start_[i] = s;
        world_->set_state(int(i), s);
    }
}

FloatingDriver::FloatingDriver(const FloatingSystem& system, int body)
    : system_(system), body_(body), mks_{system.mks().at(std::size_t(body))} {}

std::string FloatingDriver::name() const {
    return "floating body mk " + std::to_string(mks_.front());
}

}  // namespace surge::solver
