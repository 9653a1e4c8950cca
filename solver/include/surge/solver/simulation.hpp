// The solver as the run loop sees it: a state that advances one time step at a time.
// The physics lives behind this (kernels, equations, boundary models, integrators);
// the run loop (output, checkpoints, signals, progress) lives in front of it and does
// not know which equations run.
#pragma once

#include "surge/core/case_model.hpp"
#include "surge/core/h5.hpp"
#include "surge/solver/bodies/floating_record.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace surge::solver {

// Why a fluid particle left the simulation (docs/design.md §3, excluded particles).
enum class ExclusionReason : std::uint8_t { DensityLow, DensityHigh, NonFinite, OutOfDomain, None };
const char* to_string(ExclusionReason r);

struct ExcludedParticle {
    double time = 0;
    std::uint32_t id = 0;
    Vec3 position{0, 0, 0};
    Vec3 velocity{0, 0, 0};
    float rho = 0;
    ExclusionReason reason = ExclusionReason::NonFinite;
};

// One output frame, particles in id order (excluded particles are absent).
struct Snapshot {
    double time = 0;
    std::vector<std::uint32_t> id;
    std::vector<double> pos;     // 3 per particle
    std::vector<float> vel;      // 3 per particle
    std::vector<float> rho;
    std::vector<float> press;
    std::vector<ParticleType> type;
    std::vector<std::uint16_t> mk;
    std::size_t size() const { return id.size(); }
};

// Where the wall time of the steps goes (run_summary.json "phases"; bench/README.md).
enum class Phase : int {
    NeighbourSearch,   // cells, the sort and the permutation of every array
    Boundary,          // mDBC ghost nodes (DBC boundary densities are part of Interaction)
    Interaction,       // equation of state and the pair loops
    Integration,       // predictor, corrector, exclusion checks, moving boundaries
    Bodies,            // floating bodies: fluid forces and ODE
    Output,            // part files, checkpoints, gauges (timed by the run loop)
    Count
};
const char* to_string(Phase p);

struct PhaseTimes {
    double seconds[int(Phase::Count)] = {};
    double& operator[](Phase p) { return seconds[int(p)]; }
    double operator[](Phase p) const { return seconds[int(p)]; }
};

struct Counters {
    std::uint64_t steps = 0;
    std::uint64_t dtmin_steps = 0;          // steps whose dt was clamped to dtmin
    std::uint64_t pair_interactions = 0;    // neighbour pairs evaluated (within 2h), summed
    std::uint64_t excluded = 0;
    PhaseTimes phases;                      // wall seconds per phase in this process (not saved)
};

// Thrown by advance() on a blow-up: names the step and the particle.
struct BlowUp : std::runtime_error {
    BlowUp(const std::string& what, std::uint64_t step_, std::uint32_t particle_id_)
        : std::runtime_error(what), step(step_), particle_id(particle_id_) {}
    std::uint64_t step;
    std::uint32_t particle_id;
};

class Simulation {
public:
    virtual ~Simulation() = default;
    // The case's 2-D or 3-D solver, set up from the case (uses model.parameters etc.).
    static std::unique_ptr<Simulation> create(const CaseModel& model);

    virtual double time() const = 0;
    virtual double last_dt() const = 0;
    virtual const Counters& counters() const = 0;
    virtual std::size_t particle_count() const = 0;   // particles still in the simulation
    virtual std::size_t fluid_count() const = 0;

    // One time step (variable or fixed dt). Throws BlowUp when the state is no longer
    // finite or more than PartsOutMax of the fluid has been excluded.
    virtual void advance() = 0;
    // Particles excluded since the last call, in the order they went.
    virtual std::vector<ExcludedParticle> take_excluded() = 0;

    virtual Snapshot snapshot() const = 0;

    // Full restartable state (particles, time, step, counters, dt, integrator and body
    // state) into / from an open HDF5 file under `group`. Restoring and advancing must
    // give bit-identical results to never having stopped.
    virtual void save_state(h5::File& f, const std::string& group) const = 0;
    virtual void load_state(const h5::File& f, const std::string& group) = 0;

    // Bytes of particle storage in use (for memory per particle).
    virtual std::size_t memory_bytes() const = 0;

    // Floating bodies now (out/floating.csv); empty for a case without floatings.
    virtual std::vector<FloatingRecord> floating_records() const { return {}; }

    // The force the fluid exerts now on the boundary particles of absolute mk `mk` (force
    // gauges): sum of m_k a_k, a_k from the scheme's wall-force terms over each particle's
    // fluid neighbours, as for a floating body (bodies/floating_force.hpp). Case axes; in
    // 2-D, N per metre of width. Refreshes the pressures from the densities of now (the next
    // interaction computes them again from the same densities, so the run is unchanged).
    // This default throws RunError: a solver without wall forces cannot measure one.
    virtual Vec3 fluid_force_on(int mk);
};

}  // namespace surge::solver
