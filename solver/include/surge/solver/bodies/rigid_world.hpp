// Rigid bodies with contact and Coulomb friction, and links (joints and springs) between
// them, on ODE (Open Dynamics Engine, double).
//
// The SPH side hands each body its fluid force and torque; this world adds gravity,
// resolves contacts against fixed geometry and between bodies, and advances the bodies.
// Nothing here knows about particles: the coupling (solver side) moves them rigidly.
#pragma once

#include "surge/core/case_model.hpp"

#include <Eigen/Geometry>

#include <memory>
#include <vector>

namespace surge::solver {

// Contact surface parameters of one pair, from execution/special/chrono (Kfric, Sfric,
// Restitution_Coefficient) of the two sides.
struct ContactMaterial {
    double kfric = 0.6;        // kinetic Coulomb coefficient
    double sfric = -1;         // static coefficient (< 0: same as kfric)
    double restitution = 0;    // 0 = perfectly inelastic
};

// Combination of two sides' materials for one contact (DualSPHysics/Chrono take the
// minimum friction and the mean restitution of the pair; we do the same).
ContactMaterial combine(const ContactMaterial& a, const ContactMaterial& b);

// Friction coefficient used for one contact given its tangential slip speed: static
// below `stick_speed`, kinetic above (the single coefficient ODE's LCP accepts).
double friction_coefficient(const ContactMaterial& m, double slip_speed, double stick_speed);

// A collision shape: a box (centre, full size, rotation) or a closed triangle mesh.
struct CollisionGeometry {
    enum class Kind { Box, Mesh } kind = Kind::Box;
    Vec3 center{0, 0, 0};
    Vec3 size{0, 0, 0};
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    std::vector<double> vertices;  // Mesh: x, y, z per vertex (world frame for fixed geometry)
    std::vector<int> triangles;    // Mesh: three vertex indices per triangle
};

struct RigidBodySpec {
    double mass = 0;
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the centre of mass, world axes
    Vec3 center{0, 0, 0};                               // centre of mass
    Vec3 linear_velocity{0, 0, 0};
    Vec3 angular_velocity{0, 0, 0};                     // rad/s
    Vec3 translation_dof{1, 1, 1};                      // 0 locks that world axis
    Vec3 rotation_dof{1, 1, 1};
    CollisionGeometry shape;                            // centre in world frame at start
    ContactMaterial material;
};

struct ContactSettingsOde {
    double allowed_overlap = 0;   // m: distancedp * dp (ODE's contact surface layer)
    double erp = 0.2;             // fraction of remaining overlap corrected per step
    // Contact compliance relative to the pair's mass: each contact gets ODE's CFM =
    // contact_compliance * dt / m (m: the body's mass, or the pair's reduced mass), so that
    // the contact yields the same fraction of its impulse at any Froude scale (near rigid).
    double contact_compliance = 1e-7;
    double joint_cfm = 1e-9;      // ODE's world CFM, for the joints and locked-axis motors
    double stick_speed = 1e-3;    // m/s below which the static coefficient applies
    double bounce_speed = 1e-3;   // m/s: normal impact speed below which no bounce
    int max_contacts = 16;        // per geometry pair
    bool collide = true;          // false: no contacts at all (chrono collision activate="false")
};

struct BodyState {
    Vec3 center{0, 0, 0};
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    Vec3 linear_velocity{0, 0, 0};
    Vec3 angular_velocity{0, 0, 0};
    Vec3 contact_force{0, 0, 0};    // sum of contact forces of the last step, N
    Vec3 contact_torque{0, 0, 0};   // about the centre of mass, N m
};

class RigidWorld {
public:
    RigidWorld(const Vec3& gravity, const ContactSettingsOde& settings);
    ~RigidWorld();
    RigidWorld(const RigidWorld&) = delete;
    RigidWorld& operator=(const RigidWorld&) = delete;

    int add_body(const RigidBodySpec& spec);
    void add_fixed(const CollisionGeometry& geometry, const ContactMaterial& material);
    // A link (BodyLink: hinge, spheric, linearspring, coulombdamping) between bodies body1
    // and body2 (-1: the fixed world), set up from the bodies' present (start) configuration:
    // hinge and spheric as ODE joints with the torsional spring-damper of link_laws.hpp,
    // the springs as forces between their points (link_laws.hpp), applied at every step.
    // RunError for an unknown kind, a zero hinge axis or two ends on the world.
    void add_link(const BodyLink& link, int body1, int body2);

    // Advances every body by dt under gravity, the given external (fluid) forces and torques
    // (about each centre of mass; one per body, or empty for none) and contacts.
    void step(double dt, const std::vector<Vec3>& forces, const std::vector<Vec3>& torques);

    std::size_t body_count() const;
    BodyState state(int body) const;
    // For restarts: overwrite position, orientation and velocities exactly.
    void set_state(int body, const BodyState& s);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace surge::solver
