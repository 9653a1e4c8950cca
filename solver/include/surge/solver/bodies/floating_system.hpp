// Floating bodies of a case (casedef/floatings, RigidAlgorithm 3) on one RigidWorld, with
// the links between them (execution/special/chrono link_*, RigidWorld::add_link).
//
// All bodies share one ODE world so they collide with each other as well as with the
// fixed geometry (every Fixed mk's solid, grown to its real surface). The SPH side gives
// each body its fluid force and torque; this class steps the world and says where each
// body is as a RigidPose relative to the initial configuration, so the particles follow
// rigidly: r_k = c + R (r_k0 - c0), v_k = v_c + w x (r_k - c), n_k = R n_k0.
//
// Symplectic coupling (docs/design.md §3): begin_step() remembers the bodies at t_n; the
// predictor calls advance(t_n, dt/2, F_n) and the corrector advance(t_n, dt, F_n+1/2),
// each starting from the state at t_n, so bodies and fluid use the same midpoint rule.
#pragma once

#include "surge/core/case_model.hpp"
#include "surge/solver/bodies/floating_record.hpp"
#include "surge/solver/waves/motion.hpp"
#include "surge/solver/bodies/rigid_world.hpp"

#include <memory>
#include <vector>

namespace surge::solver {

// ODE inputs of a case, exposed for tests: contact settings, fixed shapes and body specs.
ContactSettingsOde contact_settings_of(const CaseModel& model);
ContactMaterial fixed_material_of(const CaseModel& model, int mk);
RigidBodySpec body_spec_of(const CaseModel& model, const FloatingBody& body);

class FloatingSystem {
public:
    // RunError when a floating has no usable shape or the case mixes things it cannot do.
    explicit FloatingSystem(const CaseModel& model);

    std::size_t size() const { return bodies_.size(); }
    // Body index of an absolute mk, or -1.
    int body_of_mk(int mk) const;
    const std::vector<int>& mks() const { return mks_; }
    Vec3 center(int body) const { return world_->state(body).center; }

    void begin_step();
    // Moves every body from the state saved by begin_step() by h under the fluid forces
    // and torques (about each centre), gravity, contacts and the case's external forces
    // (linearforce, angularforce at t). Velocity components the case imposes (linearvel,
    // angularvel at t, as DualSPHysics takes them at the step's start) replace what the
    // forces give, and the body moves with them over h. Before FtPause (t < ft_pause) the
    // bodies are held where they are, at rest.
    void advance(double t, double h, const std::vector<Vec3>& force, const std::vector<Vec3>& torque);

    RigidPose pose(int body) const;
    std::vector<FloatingRecord> records() const;

    // Exact state for restarts (positions, quaternions, velocities, last forces).
    std::vector<double> save() const;
    void load(const std::vector<double>& data);

private:
    std::unique_ptr<RigidWorld> world_;
    struct Body {
        int mk = 0, mkbound = 0;
        double mass = 0;
        Vec3 center0{0, 0, 0};
        Vec3 translation_dof{1, 1, 1}, rotation_dof{1, 1, 1};
        VectorSeries linearvel, angularvel, linearforce, angularforce;
    };
    // The external forces and torques at t added to the fluid's (empty lists: the fluid's).
    void add_external(double t, std::vector<Vec3>& force, std::vector<Vec3>& torque) const;
    // Replaces the imposed velocity components at t of the bodies just stepped by h.
    void impose_velocities(double t, double h);
    std::vector<Body> bodies_;
    std::vector<int> mks_;
    std::vector<BodyState> start_;
    std::vector<Vec3> force_, torque_;
    double ft_pause_ = 0;
    bool planar_ = false;   // 2-D case: bodies kept exactly in the x-z plane
};

// The PoseDriver the solver's moving-boundary machinery sees for one body: its pose is
// whatever the system last computed (pose(t) ignores t: call advance() first).
class FloatingDriver : public PoseDriver {
public:
    FloatingDriver(const FloatingSystem& system, int body);
    const std::vector<int>& mks() const override { return mks_; }
    RigidPose pose(double) const override { return system_.pose(body_); }
    bool wants_force() const override { return true; }
    std::string name() const override;
    int body() const { return body_; }

private:
    const FloatingSystem& system_;
    int body_;
    std::vector<int> mks_;
};

}  // namespace surge::solver
