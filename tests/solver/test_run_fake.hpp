// A test double for Simulation, so that the run loop (outputs, restart, signals,
// blow-up handling) is tested on its own, with behaviour the test controls.
//
// Its "physics" is a deterministic nonlinear map (a forced pendulum per particle) with a
// step-dependent dt: any state the run loop lost or restored wrongly on a restart shows
// up in the part files, bit for bit. Particles are independent, so the OpenMP loop is
// bit-identical for any thread count.
#pragma once

#include "surge/core/case_file.hpp"
#include "surge/solver/simulation.hpp"

#include <cmath>
#include <map>

namespace surge::test {

struct FakeScript {
    std::uint64_t blow_up_at_step = 0;              // 0: never
    std::uint32_t blow_up_particle = 0;
    std::map<std::uint64_t, std::uint32_t> exclude; // step -> particle id to exclude
    bool floating = false;                          // one floating body (out/floating.csv)
};

class FakeSimulation : public solver::Simulation {
public:
    FakeSimulation(const CaseModel& m, FakeScript script) : script_(std::move(script)) {
        p_ = m.particles;
        for (auto t : p_.type) fluid_ += t == ParticleType::Fluid;
    }
    double time() const override { return time_; }
    double last_dt() const override { return dt_; }
    const solver::Counters& counters() const override { return c_; }
    std::size_t particle_count() const override { return p_.size(); }
    std::size_t fluid_count() const override { return fluid_; }

    void advance() override {
        const std::uint64_t step = c_.steps + 1;
        if (script_.blow_up_at_step == step)
            throw solver::BlowUp("density of particle " + std::to_string(script_.blow_up_particle) +
                                     " is not finite",
                                 step, script_.blow_up_particle);
        dt_ = 1e-3 * (1.0 + 0.25 * std::sin(0.37 * static_cast<double>(step)));
        const long n = static_cast<long>(p_.size());
#pragma omp parallel for schedule(static)
        for (long i = 0; i < n; ++i) {
            if (p_.type[i] != ParticleType::Fluid) continue;
            for (int k = 0; k < 3; k += 2) {
                double x = p_.pos[3 * i + k];
                double v = p_.vel[3 * i + k];
                v += dt_ * (-40.0 * std::sin(x) + std::cos(3.0 * time_));
                x += dt_ * v;
                p_.pos[3 * i + k] = x;
                p_.vel[3 * i + k] = static_cast<float>(v);
            }
            p_.rho[i] = static_cast<float>(1000.0 + 5.0 * std::sin(p_.pos[3 * i]));
        }
        time_ += dt_;
        c_.steps = step;
        c_.pair_interactions += 10 * p_.size();
        if (auto it = script_.exclude.find(step); it != script_.exclude.end()) remove(it->second);
    }
    std::vector<solver::ExcludedParticle> take_excluded() override {
        auto out = std::move(pending_);
        pending_.clear();
        return out;
    }
    // A body whose state is a function of time, so that every row of floating.csv differs.
    std::vector<solver::FloatingRecord> floating_records() const override {
        if (!script_.floating) return {};
        solver::FloatingRecord r;
        r.mk = 12;
        r.mkbound = 1;
        r.mass = 2;
        r.center = Vec3(time_, 0, std::sin(7 * time_));
        r.lin_vel = Vec3(1, 0, 7 * std::cos(7 * time_));
        return {r};
    }
    solver::Snapshot snapshot() const override {
        solver::Snapshot s;
        s.time = time_;
        s.id = p_.id;
        s.pos = p_.pos;
        s.vel = p_.vel;
        s.rho = p_.rho;
        for (float r : p_.rho) s.press.push_back(r - 1000.0f);
        s.type = p_.type;
        s.mk = p_.mk;
        return s;
    }
    void save_state(h5::File& f, const std::string& g) const override {
        write_particles(f, g + "/particles", p_);
        f.set_attr(g, "time", time_);
        f.set_attr(g, "dt", dt_);
        f.set_attr(g, "steps", static_cast<long long>(c_.steps));
        f.set_attr(g, "excluded", static_cast<long long>(c_.excluded));
        f.set_attr(g, "pairs", static_cast<long long>(c_.pair_interactions));
    }
    void load_state(const h5::File& f, const std::string& g) override {
        p_ = read_particles(f, g + "/particles");
        time_ = f.attr_double(g, "time");
        dt_ = f.attr_double(g, "dt");
        c_.steps = static_cast<std::uint64_t>(f.attr_int(g, "steps"));
        c_.excluded = static_cast<std::uint64_t>(f.attr_int(g, "excluded"));
        c_.pair_interactions = static_cast<std::uint64_t>(f.attr_int(g, "pairs"));
        fluid_ = 0;
        for (auto t : p_.type) fluid_ += t == ParticleType::Fluid;
    }
    std::size_t memory_bytes() const override { return p_.size() * 64; }

private:
    void remove(std::uint32_t id) {
        for (std::size_t i = 0; i < p_.size(); ++i) {
            if (p_.id[i] != id) continue;
            solver::ExcludedParticle e;
            e.time = time_;
            e.id = id;
            e.position = p_.position(i);
            e.velocity = p_.velocity(i);
            e.rho = p_.rho[i];
            e.reason = solver::ExclusionReason::OutOfDomain;
            pending_.push_back(e);
            ParticleArrays q;
            for (std::size_t j = 0; j < p_.size(); ++j)
                if (j != i)
                    q.push_back(p_.id[j], p_.position(j), p_.velocity(j), p_.rho[j], p_.mass[j],
                                p_.type[j], p_.mk[j], p_.normal_of(j));
            p_ = std::move(q);
            --fluid_;
            ++c_.excluded;
            return;
        }
    }

    FakeScript script_;
    ParticleArrays p_;
    double time_ = 0, dt_ = 0;
    solver::Counters c_;
    std::size_t fluid_ = 0;
    std::vector<solver::ExcludedParticle> pending_;
};

// A 2-D case of nx * nz fluid particles above one row of boundary, written to dir/case.h5.
inline CaseModel fake_case(int nx = 6, int nz = 5) {
    CaseModel m;
    m.name = "fake";
    m.dim = 2;
    m.dp = 0.01;
    m.parameters.time_max = 0.1;
    m.parameters.time_out = 0.02;
    std::uint32_t id = 0;
    for (int i = 0; i < nx; ++i)
        m.particles.push_back(id++, Vec3(i * m.dp, 0, 0), Vec3(0, 0, 0), 1000, 0.1f,
                              ParticleType::Fixed, 11, Vec3(0, 0, 1));
    for (int k = 1; k <= nz; ++k)
        for (int i = 0; i < nx; ++i)
            m.particles.push_back(id++, Vec3(i * m.dp + 0.1, 0, k * m.dp), Vec3(0.1 * i, 0, 0),
                                  1000, 0.1f, ParticleType::Fluid, 1, Vec3(0, 0, 0));
    return m;
}

}  // namespace surge::test
