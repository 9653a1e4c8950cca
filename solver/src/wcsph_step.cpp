// Wcsph: one time step (docs/design.md §3, time integration, dt and exclusion).
#include "surge/core/errors.hpp"
#include "surge/solver/integrators.hpp"
#include "surge/solver/interaction.hpp"
#include "surge/solver/mdbc.hpp"
#include "surge/solver/wcsph.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace surge::solver {

// Below this many particles a step is a few hundred microseconds and OpenMP barriers
// (painful on a busy machine) cost more than they save; results are the same either way.
constexpr std::size_t kParallelMin = 2048;

// Pressure from the EOS, and the component-wise copies the pair loop reads, padded by
// kLanes particles far away (so a block of lanes may run past the last particle).
template <int D>
void Wcsph<D>::compute_pressure() {
    const std::size_t n = p_.size(), np = n + kLanes;
    press_.resize(np);
    hrho_.resize(np);
    for (int k = 0; k < D; ++k) {
        hx_[k].resize(np);
        hv_[k].resize(np);
    }
    const TaitEos eos = ph_.eos;
#pragma omp parallel for schedule(static) if (n > 2 * kParallelMin)
    for (std::size_t i = 0; i < n; ++i) {
        press_[i] = eos.pressure(p_.rho[i]);
        hrho_[i] = p_.rho[i];
        for (int k = 0; k < D; ++k) {
            hx_[k][i] = p_.pos[i][k];
            hv_[k][i] = p_.vel[i][k];
        }
    }
    for (std::size_t i = n; i < np; ++i) {
        press_[i] = 0;
        hrho_[i] = 1;
        for (int k = 0; k < D; ++k) {
            hx_[k][i] = 1e30;
            hv_[k][i] = 0;
        }
    }
}

template <int D>
template <class Kernel>
void Wcsph<D>::mdbc_with(const Kernel& k) {
    const std::size_t nb = nbound_;
#pragma omp parallel for schedule(dynamic, 256) if (p_.size() > kParallelMin)
    for (std::size_t i = 0; i < nb; ++i)
        p_.rho[i] = mdbc_density<D>(k, ph_, grid_, p_.pos.data(), p_.rho.data(), p_.pos[i],
                                    p_.normal[i]).rho;
}

template <int D>
void Wcsph<D>::apply_mdbc() {
    if (kernel_ == 2) mdbc_with(WendlandKernel<D>(ph_.h));
    else mdbc_with(CubicSplineKernel<D>(ph_.h));
}

template <int D>
template <class Kernel>
typename Wcsph<D>::StepReduce Wcsph<D>::interact_with(const Kernel& k) {
    const std::size_t n = p_.size(), nb = nbound_;
    ace_.resize(n);
    ar_.resize(n);
    ParticleView<D> pv{p_.pos.data(), p_.vel.data(), hrho_.data(), press_.data(),
                       cell_.data(), {}, {}};
    for (int k = 0; k < D; ++k) {
        pv.x[k] = hx_[k].data();
        pv.v[k] = hv_[k].data();
    }
    double ace_max2 = 0;
    float visc_dt = 0;
    std::uint64_t pairs = 0;
    const bool dbc = !mdbc_;
#pragma omp parallel reduction(max : ace_max2, visc_dt) reduction(+ : pairs) if (n > kParallelMin)
    {
        PairStats st;
        if (dbc) {
#pragma omp for schedule(dynamic, 512) nowait
            for (std::size_t i = 0; i < nb; ++i) {
                ar_[i] = boundary_continuity<D>(k, ph_, grid_, pv, std::uint32_t(i), st);
                ace_[i] = VecN<D, float>::zero();
            }
        }
#pragma omp for schedule(dynamic, 256)
        for (std::size_t i = nb; i < n; ++i) {
            fluid_interaction<D>(k, ph_, grid_, pv, std::uint32_t(i), ace_[i], ar_[i], st);
            ace_max2 = std::max(ace_max2, double(norm2(ace_[i])));
        }
        visc_dt = std::max(visc_dt, st.visc_dt);
        pairs += st.pairs;
    }
    counters_.pair_interactions += pairs;
    return {ace_max2, visc_dt};
}

template <int D>
typename Wcsph<D>::StepReduce Wcsph<D>::interact() {
    if (mdbc_) apply_mdbc();
    compute_pressure();
    if (kernel_ == 2) return interact_with(WendlandKernel<D>(ph_.h));
    return interact_with(CubicSplineKernel<D>(ph_.h));
}

// Moving boundary particles at the pose of time t (positions, velocities, mDBC normals).
template <int D>
void Wcsph<D>::place_moving(double t) {
    if (drivers_.empty()) return;
    std::vector<RigidPose> poses;
    poses.reserve(drivers_.size());
    for (const auto& d : drivers_) poses.push_back(d->pose(t));
    for (std::size_t i = 0; i < nbound_; ++i) {
        const std::int32_t s = p_.ref[i];
        if (s < 0) continue;
        const RigidPose& ps = poses[std::size_t(ref_driver_[std::size_t(s)])];
        const Vec3 r = ps.position(ref_pos0_[std::size_t(s)]);
        const Vec3 v = ps.velocity(r);
        const Vec3 nn = ps.rot * ref_n0_[std::size_t(s)];
        p_.pos[i] = fromd(r);
        for (int k = 0; k < D; ++k) {
            p_.vel[i][k] = float(v[axis_of<D>(k)]);
            p_.normal[i][k] = float(nn[axis_of<D>(k)]);
        }
    }
}

// dt = cflnumber min(dt_f, dt_cv), dt_f = min sqrt(h/|F|), dt_cv = h/(c0 + h max|v·r|/(r²+η²)).
template <int D>
double Wcsph<D>::dt_from(const StepReduce& a, const StepReduce& b) const {
    const double h = ph_.h;
    const double amax = std::sqrt(std::max(a.ace_max2, b.ace_max2));
    const double dtf = amax > 0 ? std::sqrt(h / amax) : 1e30;
    const double vd = std::max(a.visc_dt, b.visc_dt);
    const double dtcv = h / (double(ph_.c0) + h * vd);
    return cfl_ * std::min(dtf, dtcv);
}

template <int D>
double Wcsph<D>::clamp_dt(double dt) {
    if (dt_fixed_ > 0) return dt_fixed_;
    if (dt < dt_min_ || !std::isfinite(dt)) {
        ++counters_.dtmin_steps;
        return dt_min_;
    }
    return dt;
}

template <int D>
void Wcsph<D>::step_symplectic(double dt) {
    const std::size_t n = p_.size(), nb = nbound_;
    pos0_.resize(n);
    vel0_.resize(n);
    rho0_.resize(n);
    std::copy(p_.pos.begin(), p_.pos.end(), pos0_.begin());
    std::copy(p_.vel.begin(), p_.vel.end(), vel0_.begin());
    std::copy(p_.rho.begin(), p_.rho.end(), rho0_.begin());
    const float rho0 = ph_.rho0;
    const bool dbc = !mdbc_;
    // Predictor: forces at n.
    const StepReduce pre = interact();
#pragma omp parallel for schedule(static) if (n > kParallelMin)
    for (std::size_t i = 0; i < n; ++i) {
        if (i < nb) {
            // DBC: density by continuity, never below rho0 (so walls do not attract fluid).
            if (dbc) p_.rho[i] = std::max(rho0, rho0_[i] + float(0.5 * dt) * ar_[i]);
            continue;
        }
        symplectic_predict<D>(pos0_[i], vel0_[i], rho0_[i], ace_[i], ar_[i], dt, p_.pos[i],
                              p_.vel[i], p_.rho[i]);
    }
    floating_step(0.5 * dt, true);   // bodies to n+1/2 under F_n (wcsph_floating.cpp)
    place_moving(time_ + 0.5 * dt);
    // Corrector: forces at n + 1/2.
    const StepReduce cor = interact();
#pragma omp parallel for schedule(static) if (n > kParallelMin)
    for (std::size_t i = 0; i < n; ++i) {
        if (i < nb) {
            if (dbc)
                p_.rho[i] = std::max(rho0, symplectic_density(rho0_[i], p_.rho[i], ar_[i], dt));
            continue;
        }
        const float rho_half = p_.rho[i];
        symplectic_correct<D>(pos0_[i], vel0_[i], rho0_[i], rho_half, ace_[i], ar_[i], dt,
                              p_.pos[i], p_.vel[i], p_.rho[i]);
    }
    floating_step(dt, false);        // bodies n -> n+1 under F_n+1/2
    place_moving(time_ + dt);
    dt_next_ = dt_from(pre, cor);
}

template <int D>
void Wcsph<D>::step_verlet() {
    const std::size_t n = p_.size(), nb = nbound_;
    const StepReduce red = interact();
    const double dt = clamp_dt(dt_fixed_ > 0 ? dt_fixed_ : (counters_.steps == 0 ? dt_ini_ : dt_from(red, red)));
    last_dt_ = dt;
    ++verlet_count_;
    const bool euler = verlet_count_ % std::uint64_t(verlet_steps_) == 0;
    const float rho0 = ph_.rho0;
    const bool dbc = !mdbc_;
#pragma omp parallel for schedule(static) if (n > kParallelMin)
    for (std::size_t i = 0; i < n; ++i) {
        const VecN<D, float> v = p_.vel[i];
        const float r = p_.rho[i];
        if (i < nb) {
            if (dbc) {
                const float rn = euler ? r + float(dt) * ar_[i] : p_.rho_m1[i] + 2.f * float(dt) * ar_[i];
                p_.rho[i] = std::max(rho0, rn);
                p_.rho_m1[i] = r;
            }
            continue;
        }
        verlet_step<D>(euler, p_.vel_m1[i], p_.rho_m1[i], ace_[i], ar_[i], dt, p_.pos[i],
                       p_.vel[i], p_.rho[i]);
        p_.vel_m1[i] = v;
        p_.rho_m1[i] = r;
    }
    place_moving(time_ + dt);
}

template <int D>
void Wcsph<D>::advance() {
    if (step_algorithm_ == 2) {
        const double dt = clamp_dt(dt_next_);
        last_dt_ = dt;
        step_symplectic(dt);
    } else {
        step_verlet();
    }
    time_ += last_dt_;
    ++counters_.steps;
    exclude_and_check();
    sort_and_compact();
}

// Fluid leaving the valid state is removed (docs/design.md §3, excluded particles).
template <int D>
void Wcsph<D>::exclude_and_check() {
    const std::size_t n = p_.size(), nb = nbound_;
    for (std::size_t i = 0; i < nb; ++i)
        if (!std::isfinite(p_.rho[i])) {
            std::ostringstream os;
            os << "boundary particle " << p_.id[i] << " has a non-finite density at step "
               << counters_.steps << " (t=" << time_ << " s)";
            throw BlowUp(os.str(), counters_.steps, p_.id[i]);
        }
    std::size_t gone_now = 0;
    for (std::size_t i = nb; i < n; ++i) {
        bool finite = std::isfinite(p_.rho[i]);
        bool inside = true;
        for (int k = 0; k < D; ++k) {
            finite = finite && std::isfinite(p_.pos[i][k]) && std::isfinite(p_.vel[i][k]);
            inside = inside && p_.pos[i][k] >= dom_lo_[k] && p_.pos[i][k] <= dom_hi_[k];
        }
        ExclusionReason why;
        if (!finite) why = ExclusionReason::NonFinite;
        else if (!inside) why = ExclusionReason::OutOfDomain;
        else if (p_.rho[i] < rho_out_min_) why = ExclusionReason::DensityLow;
        else if (p_.rho[i] > rho_out_max_) why = ExclusionReason::DensityHigh;
        else continue;
        gone_[i] = 1;
        ++gone_now;
        ExcludedParticle e;
        e.time = time_;
        e.id = p_.id[i];
        e.position = to3(p_.pos[i]);
        Vec3 v{0, 0, 0};
        for (int k = 0; k < D; ++k) v[axis_of<D>(k)] = p_.vel[i][k];
        e.velocity = v;
        e.rho = p_.rho[i];
        e.reason = why;
        excluded_.push_back(e);
    }
    if (gone_now == 0) return;
    counters_.excluded += gone_now;
    const std::size_t fluid_left = n - nb - gone_now;
    if (fluid_initial_ > 0 &&
        (fluid_left == 0 || double(counters_.excluded) > parts_out_max_ * double(fluid_initial_))) {
        const ExcludedParticle& last = excluded_.back();
        std::ostringstream os;
        os << counters_.excluded << " of " << fluid_initial_ << " fluid particles excluded by step "
           << counters_.steps << " (t=" << time_ << " s; PartsOutMax=" << parts_out_max_
           << "); last: particle " << last.id << ", " << to_string(last.reason);
        throw BlowUp(os.str(), counters_.steps, last.id);
    }
}

template <int D>
std::vector<ExcludedParticle> Wcsph<D>::take_excluded() {
    std::vector<ExcludedParticle> out;
    out.swap(excluded_);
    return out;
}

template void Wcsph<2>::advance();
template void Wcsph<3>::advance();
template std::vector<ExcludedParticle> Wcsph<2>::take_excluded();
template std::vector<ExcludedParticle> Wcsph<3>::take_excluded();

}  // namespace surge::solver
