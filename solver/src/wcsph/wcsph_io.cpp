// Wcsph: snapshots for output and the restartable state (checkpoint).
#include "surge/core/errors.hpp"
#include "surge/solver/wcsph/wcsph.hpp"

#include <algorithm>
#include <numeric>

namespace surge::solver {
namespace {

template <int D, class T>
std::vector<T> flatten(const std::vector<VecN<D, T>>& v) {
    std::vector<T> out(v.size() * D);
    for (std::size_t i = 0; i < v.size(); ++i)
        for (int k = 0; k < D; ++k) out[D * i + k] = v[i][k];
    return out;
}
template <int D, class T>
std::vector<VecN<D, T>> unflatten(const std::vector<T>& f) {
    std::vector<VecN<D, T>> out(f.size() / D);
    for (std::size_t i = 0; i < out.size(); ++i)
        for (int k = 0; k < D; ++k) out[i][k] = f[D * i + k];
    return out;
}

}  // namespace

template <int D>
Snapshot Wcsph<D>::snapshot() const {
    const std::size_t n = p_.size();
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return p_.id[a] < p_.id[b]; });
    Snapshot s;
    s.time = time_;
    s.id.resize(n);
    s.pos.resize(3 * n);
    s.vel.assign(3 * n, 0.f);
    s.rho.resize(n);
    s.press.resize(n);
    s.type.resize(n);
    s.mk.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
        const std::uint32_t i = order[j];
        s.id[j] = p_.id[i];
        const Vec3 r = to3(p_.pos[i]);
        for (int k = 0; k < 3; ++k) s.pos[3 * j + k] = r[k];
        for (int k = 0; k < D; ++k) s.vel[3 * j + axis_of<D>(k)] = p_.vel[i][k];
        s.rho[j] = p_.rho[i];
        s.press[j] = ph_.eos.pressure(p_.rho[i]);
        s.type[j] = p_.type[i];
        s.mk[j] = p_.mk[i];
    }
    return s;
}

// Everything that the next step reads, in the internal (sorted) order, so that a restored
// state re-sorts to itself and advances exactly as the uninterrupted run.
template <int D>
void Wcsph<D>::save_state(h5::File& f, const std::string& group) const {
    f.create_group(group);
    const std::string g = group + "/";
    f.write(g + "pos", flatten<D>(p_.pos), D);
    f.write(g + "vel", flatten<D>(p_.vel), D);
    f.write(g + "rho", p_.rho);
    f.write(g + "id", p_.id);
    f.write(g + "type", p_.type);
    f.write(g + "mk", p_.mk);
    f.write(g + "normal", flatten<D>(p_.normal), D);
    f.write(g + "ref", p_.ref);
    if (step_algorithm_ == 1) {
        f.write(g + "vel_m1", flatten<D>(p_.vel_m1), D);
        f.write(g + "rho_m1", p_.rho_m1);
    }
    f.write(g + "scalars", std::vector<double>{time_, last_dt_, dt_next_, double(D)});
    if (floating_) f.write(g + "floating", floating_->save());
    f.write(g + "counters",
            std::vector<std::uint64_t>{counters_.steps, counters_.dtmin_steps,
                                       counters_.pair_interactions, counters_.excluded,
                                       verlet_count_, std::uint64_t(step_algorithm_)});
}

template <int D>
void Wcsph<D>::load_state(const h5::File& f, const std::string& group) {
    const std::string g = group + "/";
    if (!f.has(group) || !f.has(g + "scalars"))
        throw RunError(f.path() + ": no solver state under '" + group + "'");
    const auto sc = f.read<double>(g + "scalars");
    const auto cn = f.read<std::uint64_t>(g + "counters");
    if (sc.size() != 4 || cn.size() != 6 || int(sc[3]) != D || int(cn[5]) != step_algorithm_)
        throw RunError(f.path() + ": solver state under '" + group +
                       "' does not match this case (dimension or StepAlgorithm)");
    ParticleSoA<D> q;
    q.pos = unflatten<D>(f.read<double>(g + "pos", D));
    q.vel = unflatten<D>(f.read<float>(g + "vel", D));
    q.rho = f.read<float>(g + "rho");
    q.id = f.read<std::uint32_t>(g + "id");
    q.type = f.read<ParticleType>(g + "type");
    q.mk = f.read<std::uint16_t>(g + "mk");
    q.normal = unflatten<D>(f.read<float>(g + "normal", D));
    q.ref = f.read<std::int32_t>(g + "ref");
    if (step_algorithm_ == 1) {
        q.vel_m1 = unflatten<D>(f.read<float>(g + "vel_m1", D));
        q.rho_m1 = f.read<float>(g + "rho_m1");
    }
    const std::size_t n = q.id.size();
    bool ok = q.pos.size() == n && q.vel.size() == n && q.rho.size() == n && q.type.size() == n &&
              q.mk.size() == n && q.normal.size() == n && q.ref.size() == n;
    for (std::int32_t r : q.ref) ok = ok && r < std::int32_t(ref_pos0_.size());
    if (!ok) throw RunError(f.path() + ": solver state under '" + group + "' is inconsistent");
    if (floating_) {
        if (!f.has(g + "floating"))
            throw RunError(f.path() + ": solver state under '" + group + "' has no floating bodies");
        floating_->load(f.read<double>(g + "floating"));
    }
    p_ = std::move(q);
    time_ = sc[0];
    last_dt_ = sc[1];
    dt_next_ = sc[2];
    counters_.steps = cn[0];
    counters_.dtmin_steps = cn[1];
    counters_.pair_interactions = cn[2];
    counters_.excluded = cn[3];
    verlet_count_ = cn[4];
    excluded_.clear();
    gone_.assign(n, 0);
    sort_and_compact();
}

template Snapshot Wcsph<2>::snapshot() const;
template Snapshot Wcsph<3>::snapshot() const;
template void Wcsph<2>::save_state(h5::File&, const std::string&) const;
template void Wcsph<3>::save_state(h5::File&, const std::string&) const;
template void Wcsph<2>::load_state(const h5::File&, const std::string&);
template void Wcsph<3>::load_state(const h5::File&, const std::string&);

}  // namespace surge::solver
