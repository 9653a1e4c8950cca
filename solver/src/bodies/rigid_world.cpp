// ODE behind RigidWorld. Choices (see docs/decisions.md, "ODE contact"):
// - dWorldStep (the exact "big matrix" LCP solver), not QuickStep: a handful of bodies,
//   and QuickStep's iterative friction leaves creep that would move a boulder which
//   static friction must hold (acceptance: < 1e-4 m in 1 s on a 1:10 slope, mu = 0.6).
//   dWorldStep has no randomised constraint ordering, so runs are reproducible.
// - Contact friction: dContactApprox1 (friction bound mu * normal force of the same
//   solve: Coulomb's law) with the first friction direction along the slip velocity, so
//   the pyramid is exact in the sliding direction; static/kinetic coefficient chosen by
//   slip speed (friction_coefficient).
// - Allowed overlap distancedp*dp as ODE's contact surface layer: contacts closer than
//   that are not pushed apart, which stops jitter of resting bodies.
// - ERP 0.2: overlap beyond the layer is removed over ~5 steps; SPH time steps
//   (1e-5..1e-4 s) make that a fraction of a millisecond.
// - Contact CFM = contact_compliance * dt / m, not a fixed value: ODE adds CFM / dt to the
//   diagonal of the contact system, whose scale is 1/m, so the contact's softness is
//   CFM m / dt, and only this choice keeps it the same under Froude scaling (masses S^3,
//   steps sqrt(S)). A fixed CFM of 1e-9 was, at dt = 1e-5 s x sqrt(S), 2e-7 of B111's 1/m
//   at scale 1 and 3.6e-4 at scale 20, and its bounces and slide differed by 1.3 %
//   (test_rigid_world.cpp).
// - Locked degrees of freedom (translationDOF / rotationDOF, and 2-D cases) as ODE
//   linear and angular motors with zero target velocity and unbounded force: exact
//   velocity constraints solved with the contacts.
#include "surge/solver/bodies/rigid_world.hpp"

#include "surge/core/errors.hpp"
#include "surge/solver/bodies/link_laws.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <cmath>
#include <mutex>

namespace surge::solver {

ContactMaterial combine(const ContactMaterial& a, const ContactMaterial& b) {
    ContactMaterial m;
    m.kfric = std::min(a.kfric, b.kfric);
    const double sa = a.sfric >= 0 ? a.sfric : a.kfric;
    const double sb = b.sfric >= 0 ? b.sfric : b.kfric;
    m.sfric = std::min(sa, sb);
    m.restitution = 0.5 * (a.restitution + b.restitution);
    return m;
}

double friction_coefficient(const ContactMaterial& m, double slip_speed, double stick_speed) {
    const double s = m.sfric >= 0 ? m.sfric : m.kfric;
    return slip_speed < stick_speed ? s : m.kfric;
}

namespace {
void init_ode_once() {
    // ODE needs one global initialisation per process; it is never undone (ODE allows it).
    static std::once_flag once;
    std::call_once(once, [] {
        dInitODE2(0);
        dAllocateODEDataForThread(dAllocateMaskAll);
    });
}

void to_ode_rotation(const Eigen::Matrix3d& r, dMatrix3 out) {
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) out[4 * i + j] = r(i, j);
        out[4 * i + 3] = 0;
    }
}

struct GeomInfo {
    int body = -1;  // -1: fixed geometry
    ContactMaterial material;
};
}  // namespace

struct RigidWorld::Impl {
    dWorldID world = nullptr;
    dSpaceID space = nullptr;
    dJointGroupID contacts = nullptr;
    ContactSettingsOde settings;
    std::vector<dBodyID> bodies;
    std::vector<GeomInfo> geom_info;             // indexed by dGeomGetData
    std::vector<dTriMeshDataID> mesh_data;
    std::vector<std::vector<double>> mesh_vertices;
    std::vector<std::vector<dTriIndex>> mesh_indices;
    std::vector<dJointFeedback> feedback;        // reused storage, one per contact
    std::vector<std::pair<int, int>> feedback_bodies;
    std::vector<BodyState> last;
    struct Link {
        BodyLink spec;
        dBodyID b1 = nullptr, b2 = nullptr;   // b2 null: the fixed world
        dJointID joint = nullptr;             // hinge, spheric
        Vec3 local1{0, 0, 0}, local2{0, 0, 0};  // springs: the points in the bodies' frames (b2 null: world)
    };
    std::vector<Link> links;

    // The link forces and torques of the present state, added to the bodies.
    void apply_links() {
        for (const Link& l : links) {
            const BodyLink& s = l.spec;
            if (s.kind == "hinge") {
                const double tau = torsion_torque(s.stiffness, s.damping, dJointGetHingeAngle(l.joint),
                                                  dJointGetHingeAngleRate(l.joint));
                dJointAddHingeTorque(l.joint, tau);
            } else if (s.kind == "spheric") {
                // The turn of body 1 relative to body 2 since the start (both start unturned).
                const Eigen::Matrix3d r1 = rotation_of(l.b1), r2 = l.b2 ? rotation_of(l.b2) : Eigen::Matrix3d::Identity();
                const Eigen::AngleAxisd turn(Eigen::Matrix3d(r1 * r2.transpose()));
                const Vec3 w = angular_velocity_of(l.b1) - (l.b2 ? angular_velocity_of(l.b2) : Vec3::Zero());
                const Vec3 tau = torsion_torque(s.stiffness, s.damping, Vec3(turn.angle() * turn.axis()), w);
                dBodyAddTorque(l.b1, tau.x(), tau.y(), tau.z());
                if (l.b2) dBodyAddTorque(l.b2, -tau.x(), -tau.y(), -tau.z());
            } else {
                Vec3 p1, v1, p2 = l.local2, v2 = Vec3::Zero();
                point_of(l.b1, l.local1, p1, v1);
                if (l.b2) point_of(l.b2, l.local2, p2, v2);
                const Vec3 d = p2 - p1;
                const double length = d.norm();
                if (!(length > 0)) continue;   // no direction: no force
                const Vec3 u = d / length;
                const double rate = (v2 - v1).dot(u);
                const double t = s.kind == "linearspring" ? spring_tension(s.stiffness, s.damping, s.rest_length, length, rate)
                                                          : coulomb_tension(s.damping, rate);
                dBodyAddForceAtPos(l.b1, t * u.x(), t * u.y(), t * u.z(), p1.x(), p1.y(), p1.z());
                if (l.b2) dBodyAddForceAtPos(l.b2, -t * u.x(), -t * u.y(), -t * u.z(), p2.x(), p2.y(), p2.z());
            }
        }
    }
    static Eigen::Matrix3d rotation_of(dBodyID b) {
        const dReal* q = dBodyGetQuaternion(b);   // w, x, y, z
        return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    }
    static Vec3 angular_velocity_of(dBodyID b) {
        const dReal* w = dBodyGetAngularVel(b);
        return Vec3(w[0], w[1], w[2]);
    }
    static void point_of(dBodyID b, const Vec3& local, Vec3& pos, Vec3& vel) {
        dVector3 p, v;
        dBodyGetRelPointPos(b, local.x(), local.y(), local.z(), p);
        dBodyGetRelPointVel(b, local.x(), local.y(), local.z(), v);
        pos = Vec3(p[0], p[1], p[2]);
        vel = Vec3(v[0], v[1], v[2]);
    }

    dGeomID make_geom(const CollisionGeometry& g) {
        if (g.kind == CollisionGeometry::Kind::Box) {
            if (!(g.size.minCoeff() > 0)) throw RunError("rigid body: box with a non-positive size");
            return dCreateBox(space, g.size.x(), g.size.y(), g.size.z());
        }
        if (g.vertices.size() < 9 || g.triangles.size() < 3)
            throw RunError("rigid body: empty collision mesh");
        mesh_vertices.push_back(g.vertices);
        mesh_indices.emplace_back(g.triangles.begin(), g.triangles.end());
        dTriMeshDataID data = dGeomTriMeshDataCreate();
        dGeomTriMeshDataBuildDouble(data, mesh_vertices.back().data(), 3 * sizeof(double),
                                    static_cast<int>(g.vertices.size() / 3),
                                    mesh_indices.back().data(),
                                    static_cast<int>(g.triangles.size()), 3 * sizeof(dTriIndex));
        mesh_data.push_back(data);
        return dCreateTriMesh(space, data, nullptr, nullptr, nullptr);
    }

    // The mass a contact between a and b (null: fixed) moves: the body's, or the reduced
    // mass m_a m_b / (m_a + m_b) of two bodies.
    static double pair_mass(dBodyID a, dBodyID b) {
        if (!a) return mass_of(b);
        if (!b) return mass_of(a);
        const double ma = mass_of(a), mb = mass_of(b);
        return ma * mb / (ma + mb);
    }
    static double mass_of(dBodyID b) {
        dMass m;
        dBodyGetMass(b, &m);
        return m.mass;
    }

    double dt = 0;   // the step being taken (contact compliance)
    void collide_pair(dGeomID a, dGeomID b) {
        const auto& ia = geom_info[reinterpret_cast<std::size_t>(dGeomGetData(a))];
        const auto& ib = geom_info[reinterpret_cast<std::size_t>(dGeomGetData(b))];
        if (ia.body < 0 && ib.body < 0) return;  // fixed against fixed
        std::vector<dContact> c(static_cast<std::size_t>(settings.max_contacts));
        const int n = dCollide(a, b, settings.max_contacts, &c[0].geom, sizeof(dContact));
        const ContactMaterial mat = combine(ia.material, ib.material);
        dBodyID ba = ia.body >= 0 ? bodies[ia.body] : nullptr;
        dBodyID bb = ib.body >= 0 ? bodies[ib.body] : nullptr;
        const double soft_cfm = n > 0 ? settings.contact_compliance * dt / pair_mass(ba, bb) : 0;
        for (int k = 0; k < n; ++k) {
            dContact& ct = c[k];
            // Relative velocity at the contact point gives the slip direction and speed.
            dVector3 va = {0, 0, 0, 0}, vb = {0, 0, 0, 0};
            if (ba) dBodyGetPointVel(ba, ct.geom.pos[0], ct.geom.pos[1], ct.geom.pos[2], va);
            if (bb) dBodyGetPointVel(bb, ct.geom.pos[0], ct.geom.pos[1], ct.geom.pos[2], vb);
            Vec3 vrel(va[0] - vb[0], va[1] - vb[1], va[2] - vb[2]);
            Vec3 nrm(ct.geom.normal[0], ct.geom.normal[1], ct.geom.normal[2]);
            Vec3 vt = vrel - vrel.dot(nrm) * nrm;
            const double slip = vt.norm();
            ct.surface.mode = dContactApprox1 | dContactSoftCFM | dContactSoftERP;
            ct.surface.mu = friction_coefficient(mat, slip, settings.stick_speed);
            ct.surface.soft_cfm = soft_cfm;
            ct.surface.soft_erp = settings.erp;
            if (slip > 1e-12) {
                ct.surface.mode |= dContactFDir1;
                vt /= slip;
                ct.fdir1[0] = vt.x();
                ct.fdir1[1] = vt.y();
                ct.fdir1[2] = vt.z();
            }
            if (mat.restitution > 0) {
                ct.surface.mode |= dContactBounce;
                ct.surface.bounce = mat.restitution;
                ct.surface.bounce_vel = settings.bounce_speed;
            }
            dJointID j = dJointCreateContact(world, contacts, &ct);
            dJointAttach(j, ba, bb);
            feedback_bodies.emplace_back(ia.body, ib.body);
            feedback.emplace_back();
            j_pending.push_back(j);
        }
    }
    std::vector<dJointID> j_pending;

    static void near_callback(void* data, dGeomID a, dGeomID b) {
        static_cast<Impl*>(data)->collide_pair(a, b);
    }
};

RigidWorld::RigidWorld(const Vec3& gravity, const ContactSettingsOde& settings)
    : impl_(std::make_unique<Impl>()) {
    init_ode_once();
    impl_->settings = settings;
    impl_->world = dWorldCreate();
    dWorldSetGravity(impl_->world, gravity.x(), gravity.y(), gravity.z());
    dWorldSetERP(impl_->world, settings.erp);
    dWorldSetCFM(impl_->world, settings.joint_cfm);
    dWorldSetContactSurfaceLayer(impl_->world, settings.allowed_overlap);
    dWorldSetAutoDisableFlag(impl_->world, 0);
    // Simple space: pairs in insertion order, so collisions are deterministic.
    impl_->space = dSimpleSpaceCreate(nullptr);
    impl_->contacts = dJointGroupCreate(0);
}

RigidWorld::~RigidWorld() {
    dJointGroupDestroy(impl_->contacts);
    dSpaceDestroy(impl_->space);  // destroys its geoms
    for (dTriMeshDataID d : impl_->mesh_data) dGeomTriMeshDataDestroy(d);
    dWorldDestroy(impl_->world);
}

int RigidWorld::add_body(const RigidBodySpec& s) {
    if (!(s.mass > 0)) throw RunError("rigid body: mass must be positive");
    dBodyID b = dBodyCreate(impl_->world);
    dMass m;
    dMassSetZero(&m);
    // ODE wants the centre of mass at the body origin: the body frame is the world frame
    // translated to the centre of mass (identity rotation at the start).
    const Eigen::Matrix3d& I = s.inertia;
    dMassSetParameters(&m, s.mass, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
    if (!dMassCheck(&m)) throw RunError("rigid body: inertia tensor is not physical");
    dBodySetMass(b, &m);
    dBodySetPosition(b, s.center.x(), s.center.y(), s.center.z());
    dBodySetLinearVel(b, s.linear_velocity.x(), s.linear_velocity.y(), s.linear_velocity.z());
    dBodySetAngularVel(b, s.angular_velocity.x(), s.angular_velocity.y(), s.angular_velocity.z());
    const int index = static_cast<int>(impl_->bodies.size());
    impl_->bodies.push_back(b);

    dGeomID g = impl_->make_geom(s.shape);
    dGeomSetBody(g, b);
    const Vec3 off = s.shape.center - s.center;
    dGeomSetOffsetPosition(g, off.x(), off.y(), off.z());
    dMatrix3 r;
    to_ode_rotation(s.shape.rotation, r);
    dGeomSetOffsetRotation(g, r);
    dGeomSetData(g, reinterpret_cast<void*>(impl_->geom_info.size()));
    impl_->geom_info.push_back({index, s.material});

    // Locked axes: motors with zero velocity and unbounded force (world axes).
    std::vector<int> lin, ang;
    for (int k = 0; k < 3; ++k) {
        if (s.translation_dof[k] == 0) lin.push_back(k);
        if (s.rotation_dof[k] == 0) ang.push_back(k);
    }
    const int params_vel[3] = {dParamVel1, dParamVel2, dParamVel3};
    const int params_fmax[3] = {dParamFMax1, dParamFMax2, dParamFMax3};
    if (!lin.empty()) {
        dJointID lm = dJointCreateLMotor(impl_->world, nullptr);
        dJointAttach(lm, b, nullptr);
        dJointSetLMotorNumAxes(lm, static_cast<int>(lin.size()));
        for (std::size_t a = 0; a < lin.size(); ++a) {
            dJointSetLMotorAxis(lm, static_cast<int>(a), 0, lin[a] == 0, lin[a] == 1, lin[a] == 2);
            dJointSetLMotorParam(lm, params_vel[a], 0);
            dJointSetLMotorParam(lm, params_fmax[a], dInfinity);
        }
    }
    if (!ang.empty()) {
        dJointID am = dJointCreateAMotor(impl_->world, nullptr);
        dJointAttach(am, b, nullptr);
        dJointSetAMotorMode(am, dAMotorUser);
        dJointSetAMotorNumAxes(am, static_cast<int>(ang.size()));
        for (std::size_t a = 0; a < ang.size(); ++a) {
            dJointSetAMotorAxis(am, static_cast<int>(a), 0, ang[a] == 0, ang[a] == 1, ang[a] == 2);
            dJointSetAMotorParam(am, params_vel[a], 0);
            dJointSetAMotorParam(am, params_fmax[a], dInfinity);
        }
    }
    impl_->last.push_back(state(index));
    return index;
}

void RigidWorld::add_fixed(const CollisionGeometry& geometry, const ContactMaterial& material) {
    dGeomID g = impl_->make_geom(geometry);
    if (geometry.kind == CollisionGeometry::Kind::Box) {
        dGeomSetPosition(g, geometry.center.x(), geometry.center.y(), geometry.center.z());
        dMatrix3 r;
        to_ode_rotation(geometry.rotation, r);
        dGeomSetRotation(g, r);
    }
    dGeomSetData(g, reinterpret_cast<void*>(impl_->geom_info.size()));
    impl_->geom_info.push_back({-1, material});
}

void RigidWorld::add_link(const BodyLink& link, int body1, int body2) {
    Impl& w = *impl_;
    const std::string where = "execution/special/chrono " + link.name + ": ";
    const bool swapped = body1 < 0;   // the world, if any, goes second
    if (swapped) std::swap(body1, body2);
    if (body1 < 0) throw RunError(where + "both ends are fixed (expected at least one floating body)");
    Impl::Link l;
    l.spec = link;
    l.b1 = w.bodies.at(std::size_t(body1));
    l.b2 = body2 >= 0 ? w.bodies.at(std::size_t(body2)) : nullptr;
    const Vec3& p = link.point1;
    if (link.kind == "hinge") {
        if (!(link.axis.norm() > 0)) throw RunError(where + "rotvector is zero");
        const Vec3 a = link.axis.normalized();
        l.joint = dJointCreateHinge(w.world, nullptr);
        dJointAttach(l.joint, l.b1, l.b2);
        dJointSetHingeAnchor(l.joint, p.x(), p.y(), p.z());
        dJointSetHingeAxis(l.joint, a.x(), a.y(), a.z());
    } else if (link.kind == "spheric") {
        l.joint = dJointCreateBall(w.world, nullptr);
        dJointAttach(l.joint, l.b1, l.b2);
        dJointSetBallAnchor(l.joint, p.x(), p.y(), p.z());
    } else if (link.kind == "linearspring" || link.kind == "coulombdamping") {
        // The points as each body carries them; a point on the world stays where it is.
        const Vec3 q1 = swapped ? link.point2 : link.point1, q2 = swapped ? link.point1 : link.point2;
        dVector3 r;
        dBodyGetPosRelPoint(l.b1, q1.x(), q1.y(), q1.z(), r);
        l.local1 = Vec3(r[0], r[1], r[2]);
        if (l.b2) {
            dBodyGetPosRelPoint(l.b2, q2.x(), q2.y(), q2.z(), r);
            l.local2 = Vec3(r[0], r[1], r[2]);
        } else {
            l.local2 = q2;
        }
    } else {
        throw RunError(where + "unknown link kind '" + link.kind + "'");
    }
    w.links.push_back(l);
}

void RigidWorld::step(double dt, const std::vector<Vec3>& forces, const std::vector<Vec3>& torques) {
    Impl& w = *impl_;
    for (std::size_t i = 0; i < w.bodies.size(); ++i) {
        if (i < forces.size()) dBodyAddForce(w.bodies[i], forces[i].x(), forces[i].y(), forces[i].z());
        if (i < torques.size())
            dBodyAddTorque(w.bodies[i], torques[i].x(), torques[i].y(), torques[i].z());
    }
    w.apply_links();
    w.feedback.clear();
    w.feedback_bodies.clear();
    w.j_pending.clear();
    w.feedback.reserve(64);
    w.dt = dt;
    if (w.settings.collide) dSpaceCollide(w.space, &w, &Impl::near_callback);
    // Feedback storage is stable only once all contacts exist (the vector may grow above).
    for (std::size_t k = 0; k < w.j_pending.size(); ++k) dJointSetFeedback(w.j_pending[k], &w.feedback[k]);
    if (dWorldStep(w.world, dt) == 0) throw RunError("rigid bodies: ODE step failed (out of memory)");
    for (std::size_t i = 0; i < w.bodies.size(); ++i) {
        w.last[i].contact_force.setZero();
        w.last[i].contact_torque.setZero();
    }
    for (std::size_t k = 0; k < w.feedback.size(); ++k) {
        const dJointFeedback& f = w.feedback[k];
        const auto [b1, b2] = w.feedback_bodies[k];
        if (b1 >= 0) {
            w.last[b1].contact_force += Vec3(f.f1[0], f.f1[1], f.f1[2]);
            w.last[b1].contact_torque += Vec3(f.t1[0], f.t1[1], f.t1[2]);
        }
        if (b2 >= 0) {
            w.last[b2].contact_force += Vec3(f.f2[0], f.f2[1], f.f2[2]);
            w.last[b2].contact_torque += Vec3(f.t2[0], f.t2[1], f.t2[2]);
        }
    }
    dJointGroupEmpty(w.contacts);
}

std::size_t RigidWorld::body_count() const { return impl_->bodies.size(); }

BodyState RigidWorld::state(int body) const {
    dBodyID b = impl_->bodies.at(static_cast<std::size_t>(body));
    BodyState s;
    const dReal* p = dBodyGetPosition(b);
    const dReal* q = dBodyGetQuaternion(b);  // w, x, y, z
    const dReal* v = dBodyGetLinearVel(b);
    const dReal* w = dBodyGetAngularVel(b);
    s.center = Vec3(p[0], p[1], p[2]);
    s.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
    s.linear_velocity = Vec3(v[0], v[1], v[2]);
    s.angular_velocity = Vec3(w[0], w[1], w[2]);
    if (static_cast<std::size_t>(body) < impl_->last.size()) {
        s.contact_force = impl_->last[body].contact_force;
        s.contact_torque = impl_->last[body].contact_torque;
    }
    return s;
}

void RigidWorld::set_state(int body, const BodyState& s) {
    dBodyID b = impl_->bodies.at(static_cast<std::size_t>(body));
    dBodySetPosition(b, s.center.x(), s.center.y(), s.center.z());
    dQuaternion q = {s.orientation.w(), s.orientation.x(), s.orientation.y(), s.orientation.z()};
    dBodySetQuaternion(b, q);
    dBodySetLinearVel(b, s.linear_velocity.x(), s.linear_velocity.y(), s.linear_velocity.z());
    dBodySetAngularVel(b, s.angular_velocity.x(), s.angular_velocity.y(), s.angular_velocity.z());
    impl_->last[body].contact_force = s.contact_force;
    impl_->last[body].contact_torque = s.contact_torque;
}

}  // namespace surge::solver
