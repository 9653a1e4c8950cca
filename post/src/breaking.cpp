// Incipient breaking of a solitary wave from the part files; method and references in
// surge/post/breaking.hpp.
#include "surge/post/breaking.hpp"

#include "surge/core/errors.hpp"
#include "surge/solver/waves/motion.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace surge::post {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNeighbourDp = 1.5;   // a particle with no fluid neighbour this near is a droplet
constexpr int kCrestHalfWidth = 4;     // a maximum this many columns from a window end is no crest
constexpr double kCapFraction = 0.8;   // the crest's cap: elevation >= 0.8 of the crest's
constexpr long kCapMaxColumns = 40;
constexpr double kMinCrestHeightDp = 2;   // crest at least this many dp above the still water
constexpr double kCrestRadiusDp = 2;   // crest particles: within this of the top particle
constexpr double kOverhangGapDp = 3;   // consecutive particle centres further apart: dry gap
constexpr int kCelerityHalfWindow = 5;   // 11 outputs (breaking.hpp, step 4)
constexpr int kCelerityMinPoints = 8;     // of them with a crest

double px(const Part& p, std::size_t i) { return p.pos[3 * i]; }
double pz(const Part& p, std::size_t i) { return p.pos[3 * i + 2]; }

std::string fmt(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

double lerp(double a, double b, double f) { return a + f * (b - a); }

// Face of the piston (its particles' largest x + dp/2) in this part; NaN without a piston.
double piston_face(const Part& p, const CaseModel& c) {
    double face = -std::numeric_limits<double>::infinity();
    for (const auto& piston : c.pistons) {
        const int mk = solver::absolute_mkbound(c, piston.mkbound);
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p.mk[i] == mk && p.type[i] != ParticleType::Fluid) face = std::max(face, px(p, i));
    }
    return std::isfinite(face) ? face + c.dp / 2 : kNaN;
}

}  // namespace

Columns fluid_columns(const Part& p, double dp, double x0, double x1) {
    Columns c;
    c.x0 = x0;
    c.dx = dp;
    const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil((x1 - x0) / dp)));
    c.particles.assign(n, {});
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.type[i] != ParticleType::Fluid) continue;
        const double col = std::floor((px(p, i) - x0) / dp);
        if (col < 0 || col >= static_cast<double>(n)) continue;
        c.particles[static_cast<std::size_t>(col)].push_back(i);
    }
    for (auto& v : c.particles)
        std::sort(v.begin(), v.end(), [&](std::size_t a, std::size_t b) { return pz(p, a) < pz(p, b); });
    // Isolation: another fluid particle within 1.5 dp, looked for in this column and its
    // two neighbours (1.5 dp < 2 columns), by z order.
    const double r = kNeighbourDp * dp;
    c.isolated.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        c.isolated[k].assign(c.particles[k].size(), true);
        for (std::size_t a = 0; a < c.particles[k].size(); ++a) {
            const std::size_t i = c.particles[k][a];
            bool found = false;
            for (std::size_t q = (k == 0 ? 0 : k - 1); q <= std::min(n - 1, k + 1) && !found; ++q) {
                const auto& col = c.particles[q];
                auto it = std::lower_bound(col.begin(), col.end(), pz(p, i) - r,
                                           [&](std::size_t j, double z) { return pz(p, j) < z; });
                for (; it != col.end() && pz(p, *it) <= pz(p, i) + r; ++it) {
                    if (*it == i) continue;
                    const double dx = px(p, *it) - px(p, i), dz = pz(p, *it) - pz(p, i);
                    if (dx * dx + dz * dz <= r * r) {
                        found = true;
                        break;
                    }
                }
            }
            c.isolated[k][a] = !found;
        }
    }
    return c;
}

Profile surface_profile(const Part& p, const Columns& c, double dp) {
    Profile pr;
    pr.x0 = c.x0;
    pr.dx = c.dx;
    pr.top.assign(c.particles.size(), kNaN);
    pr.top_particle.assign(c.particles.size(), -1);
    for (std::size_t k = 0; k < c.particles.size(); ++k) {
        for (std::size_t a = c.particles[k].size(); a-- > 0;) {
            if (c.isolated[k][a]) continue;
            const std::size_t i = c.particles[k][a];
            pr.top[k] = pz(p, i) + dp / 2;
            pr.top_particle[k] = static_cast<long>(i);
            break;
        }
    }
    return pr;
}

std::optional<Crest> find_crest(const Profile& p, double x_min, double x_max, double swl,
                                double min_height) {
    long best = -1;
    for (std::size_t k = 0; k < p.top.size(); ++k) {
        const double x = p.x(k);
        if (x < x_min || x > x_max || !std::isfinite(p.top[k])) continue;
        if (best < 0 || p.top[k] > p.top[static_cast<std::size_t>(best)]) best = static_cast<long>(k);
    }
    if (best < 0) return std::nullopt;
    const auto b = static_cast<std::size_t>(best);
    // A maximum on the region's edge is the wave entering or leaving, not its crest.
    const double margin = kCrestHalfWidth * p.dx;
    if (p.x(b) - margin < x_min || p.x(b) + margin > x_max) return std::nullopt;
    if (p.top[b] - swl < min_height) return std::nullopt;
    Crest c;
    c.column = b;
    c.top = p.top[b];
    c.particle = static_cast<std::size_t>(p.top_particle[b]);
    c.x = p.x(b);
    // Least-squares parabola top = a s^2 + b s + c0 in s = x - x(b) over the crest's cap:
    // the contiguous columns around b whose elevation is at least 0.8 of the crest's (at
    // least +-2, at most +-40 columns); its vertex refines the crest when inside the cap.
    const double level = swl + kCapFraction * (p.top[b] - swl);
    auto in_cap = [&](long k) {
        return k >= 0 && k < static_cast<long>(p.top.size()) &&
               std::isfinite(p.top[static_cast<std::size_t>(k)]) &&
               p.top[static_cast<std::size_t>(k)] >= level;
    };
    long lo = best, hi = best;
    while (best - lo < kCapMaxColumns && in_cap(lo - 1)) --lo;
    while (hi - best < kCapMaxColumns && in_cap(hi + 1)) ++hi;
    lo = std::min(lo, best - 2);
    hi = std::max(hi, best + 2);
    double S[5] = {0, 0, 0, 0, 0}, T[3] = {0, 0, 0};
    int used = 0;
    for (long k = lo; k <= hi; ++k) {
        if (k < 0 || k >= static_cast<long>(p.top.size())) continue;
        const double z = p.top[static_cast<std::size_t>(k)];
        if (!std::isfinite(z)) continue;
        const double s = static_cast<double>(k - best) * p.dx;
        double sp = 1;
        for (int e = 0; e < 5; ++e, sp *= s) S[e] += sp;
        T[0] += z;
        T[1] += z * s;
        T[2] += z * s * s;
        ++used;
    }
    if (used >= 5) {
        // Normal equations [S4 S3 S2; S3 S2 S1; S2 S1 S0] (a, b, c0) = (T2, T1, T0), Cramer.
        const double m[3][3] = {{S[4], S[3], S[2]}, {S[3], S[2], S[1]}, {S[2], S[1], S[0]}};
        auto det3 = [](const double q[3][3]) {
            return q[0][0] * (q[1][1] * q[2][2] - q[1][2] * q[2][1]) -
                   q[0][1] * (q[1][0] * q[2][2] - q[1][2] * q[2][0]) +
                   q[0][2] * (q[1][0] * q[2][1] - q[1][1] * q[2][0]);
        };
        const double D = det3(m);
        if (std::abs(D) > 0) {
            double ma[3][3], mb[3][3];
            const double rhs[3] = {T[2], T[1], T[0]};
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) {
                    ma[i][j] = j == 0 ? rhs[i] : m[i][j];
                    mb[i][j] = j == 1 ? rhs[i] : m[i][j];
                }
            const double a = det3(ma) / D, bb = det3(mb) / D;
            if (a < 0) {
                const double s = -bb / (2 * a);
                if (s >= static_cast<double>(lo - best) * p.dx && s <= static_cast<double>(hi - best) * p.dx)
                    c.x = p.x(b) + s;
            }
        }
    }
    return c;
}

double crest_velocity(const Part& p, const Columns& cols, const Crest& c, double radius) {
    const double x0 = px(p, c.particle), z0 = pz(p, c.particle);
    const long reach = static_cast<long>(std::ceil(radius / cols.dx)) + 1;
    double best = p.vel[3 * c.particle];
    for (long k = static_cast<long>(c.column) - reach; k <= static_cast<long>(c.column) + reach; ++k) {
        if (k < 0 || k >= static_cast<long>(cols.particles.size())) continue;
        for (std::size_t i : cols.particles[static_cast<std::size_t>(k)]) {
            const double dx = px(p, i) - x0, dz = pz(p, i) - z0;
            if (dx * dx + dz * dz <= radius * radius) best = std::max(best, double(p.vel[3 * i]));
        }
    }
    return best;
}

double still_water_level(const Profile& p, double x_min, double x_max) {
    std::vector<double> tops;
    for (std::size_t k = 0; k < p.top.size(); ++k)
        if (p.x(k) >= x_min && p.x(k) <= x_max && std::isfinite(p.top[k])) tops.push_back(p.top[k]);
    if (tops.empty()) return kNaN;
    std::nth_element(tops.begin(), tops.begin() + tops.size() / 2, tops.end());
    return tops[tops.size() / 2];
}

double bed_elevation(const Part& p, double x, double dp) {
    double z = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.type[i] == ParticleType::Fixed && std::abs(px(p, i) - x) <= dp) z = std::max(z, pz(p, i));
    return std::isfinite(z) ? z + dp / 2 : kNaN;
}

std::vector<std::optional<double>> crest_celerity(const std::vector<double>& t,
                                                  const std::vector<std::optional<double>>& x,
                                                  int half_window, int min_points) {
    const long n = static_cast<long>(t.size());
    const long m = half_window;
    const long need = std::min<long>(std::max(min_points, 2), 2 * m + 1);
    std::vector<std::optional<double>> c(t.size());
    for (long k = m; k + m < n; ++k) {
        double tm = 0, xm = 0;
        long count = 0, before = 0, after = 0;
        for (long j = k - m; j <= k + m; ++j) {
            if (!x[j]) continue;
            tm += t[j];
            xm += *x[j];
            ++count;
            before += j < k;
            after += j > k;
        }
        // Enough crests, on both sides of t_k: a slope from one side only would be a
        // derivative somewhere else.
        if (count < need || before == 0 || after == 0) continue;
        tm /= static_cast<double>(count);
        xm /= static_cast<double>(count);
        double stx = 0, stt = 0;
        for (long j = k - m; j <= k + m; ++j) {
            if (!x[j]) continue;
            stx += (t[j] - tm) * (*x[j] - xm);
            stt += (t[j] - tm) * (t[j] - tm);
        }
        if (stt > 0) c[k] = stx / stt;
    }
    return c;
}

std::optional<Crossing> kinematic_crossing(const std::vector<std::optional<double>>& u,
                                           const std::vector<std::optional<double>>& c) {
    auto valid = [&](std::size_t k) { return u[k] && c[k] && *c[k] > 0; };
    for (std::size_t k = 0; k < u.size() && k < c.size(); ++k) {
        if (!valid(k) || *u[k] < *c[k]) continue;
        Crossing x{k, 1.0};
        if (k > 0 && valid(k - 1)) {
            const double d0 = *u[k - 1] - *c[k - 1], d1 = *u[k] - *c[k];
            x.f = d0 / (d0 - d1);   // d0 < 0 <= d1
        }
        return x;
    }
    return std::nullopt;
}

namespace {
// No fluid particle within 1.5 dp of (x, z): the middle of a gap in one column is a real air
// pocket, not a column left sparse by the particles' disorder (the neighbours fill it).
bool dry_at(const Part& p, const Columns& c, std::size_t k, double x, double z) {
    const double r = kNeighbourDp * c.dx;
    for (long q = static_cast<long>(k) - 2; q <= static_cast<long>(k) + 2; ++q) {
        if (q < 0 || q >= static_cast<long>(c.particles.size())) continue;
        for (std::size_t j : c.particles[static_cast<std::size_t>(q)]) {
            const double dx = px(p, j) - x, dz = pz(p, j) - z;
            if (dx * dx + dz * dz < r * r) return false;
        }
    }
    return true;
}
}  // namespace

std::optional<double> find_overhang(const Part& p, const Columns& c, double crest_x,
                                    double x_max, double gap) {
    for (std::size_t k = 0; k < c.particles.size(); ++k) {
        const double xc = c.x0 + (static_cast<double>(k) + 0.5) * c.dx;
        if (xc <= crest_x || xc > x_max) continue;
        double above = kNaN;   // z of the next non-isolated particle above, scanning down
        for (std::size_t a = c.particles[k].size(); a-- > 0;) {
            if (c.isolated[k][a]) continue;
            const std::size_t i = c.particles[k][a];
            const double z = pz(p, i);
            if (std::isfinite(above) && above - z > gap && dry_at(p, c, k, px(p, i), (above + z) / 2))
                return xc;
            above = z;
        }
    }
    return std::nullopt;
}

double column_origin(double anchor, double x, double dp) {
    return anchor + std::floor((x - anchor) / dp) * dp;
}

CrestSample measure_crest(const Part& p, double dp, double anchor, double x_min, double x_max,
                          double swl, double ahead) {
    // Columns over the window and the overhang's reach, plus 40 + 4 columns either side
    // (the cap's parabola and the crest's velocity ring look that far).
    const double pad = (kCapMaxColumns + 4) * dp;
    const Columns cols = fluid_columns(p, dp, column_origin(anchor, x_min - pad, dp),
                                       x_max + ahead + pad);
    const Profile prof = surface_profile(p, cols, dp);
    CrestSample s;
    s.t = p.time;
    if (const auto crest = find_crest(prof, x_min, x_max, swl, kMinCrestHeightDp * dp)) {
        s.x = crest->x;
        s.top = crest->top;
        s.u = crest_velocity(p, cols, *crest, kCrestRadiusDp * dp);
        s.overhang_x = find_overhang(p, cols, crest->x, crest->x + ahead, kOverhangGapDp * dp);
    }
    return s;
}

void locate_breaking(BreakingResult& r, const std::string& where) {
    std::vector<double> t;
    std::vector<std::optional<double>> x, u;
    for (const auto& s : r.samples) {
        t.push_back(s.t);
        x.push_back(s.x);
        u.push_back(s.u);
    }
    r.celerity = crest_celerity(t, x, kCelerityHalfWindow, kCelerityMinPoints);
    const auto cross = kinematic_crossing(u, r.celerity);
    if (!cross) {
        double ratio = -std::numeric_limits<double>::infinity();
        double at = kNaN;
        for (std::size_t k = 0; k < u.size(); ++k)
            if (u[k] && r.celerity[k] && *r.celerity[k] > 0 && *u[k] / *r.celerity[k] > ratio) {
                ratio = *u[k] / *r.celerity[k];
                at = t[k];
            }
        const double last = t.empty() ? kNaN : t.back();
        throw RunError(where + ": no breaking found: the crest particle velocity u_c never reached "
                       "the crest celerity c up to t = " + fmt(last) + " s" +
                       (std::isfinite(at) ? " (largest u_c/c " + fmt(ratio) + " at t = " + fmt(at) + " s)"
                                          : " (no crest with a celerity in the wave region " +
                                                fmt(r.x_min) + ".." + fmt(r.x_max) + " m)"));
    }
    const std::size_t k = cross->k;
    const std::size_t k0 = cross->f < 1 ? k - 1 : k;
    const double f = cross->f < 1 ? cross->f : 0;
    const auto& a = r.samples[k0];
    const auto& b = r.samples[k];
    r.tb = lerp(a.t, b.t, f);
    r.xb = lerp(*a.x, *b.x, f);
    r.breaker_height = lerp(*a.top, *b.top, f) - r.swl;
    r.crest_celerity = lerp(*r.celerity[k0], *r.celerity[k], f);
    r.crest_velocity = lerp(*a.u, *b.u, f);
    for (const auto& s : r.samples)
        if (s.overhang_x) {
            r.front_vertical_x = s.overhang_x;
            r.front_vertical_t = s.t;
            break;
        }
}

BreakingResult find_breaking(const RunFolder& run, const BreakingRequest& req) {
    const CaseModel& c = run.config();
    const std::string where = run.dir().string();
    if (c.dim != 2)
        throw RunError(where + ": surge post breaking needs a 2-D case (x-z plane); this one is 3-D");
    const double dp = c.dp;
    const double dom0 = c.domain.min.x(), dom1 = c.domain.max.x();
    auto check_in_domain = [&](const char* opt, double v) {
        if (v < dom0 || v > dom1)
            throw InputError(opt, 0, "", fmt(v) + " m lies outside the case domain in x [" +
                                             fmt(dom0) + ", " + fmt(dom1) + "] m");
    };
    if (req.x_min) check_in_domain("--x-min", *req.x_min);
    if (req.x_max) check_in_domain("--x-max", *req.x_max);
    const double x_max = req.x_max.value_or(dom1);
    // Default start of the wave region: 2 still-water depths ahead of the piston face
    // (where the generated wave has its shape), following the piston as it moves.
    const double depth = c.pistons.empty() ? 0 : c.pistons.front().depth;
    auto region_start = [&](const Part& p) {
        if (req.x_min) return *req.x_min;
        const double face = piston_face(p, c);
        return std::isfinite(face) ? face + 2 * depth : dom0;
    };

    BreakingResult r;
    const Part first = run.read(0);
    r.x_min = region_start(first);
    r.x_max = x_max;
    const double min_span = 2 * (kCrestHalfWidth + 1) * dp;
    if (r.x_max - r.x_min < min_span)
        throw InputError(req.x_min ? "--x-min" : "--x-max", 0, "",
                         "wave region [" + fmt(r.x_min) + ", " + fmt(r.x_max) +
                             "] m is empty or narrower than " + fmt(min_span) + " m (10 dp)");
    // Columns are centred on the lattice's columns (particle x = pointref.x + i dp at rest):
    // edges half-way between, so a column holds one lattice column, not two or none.
    const double anchor = c.pointref.x() + dp / 2;
    {
        const Columns cols = fluid_columns(first, dp, column_origin(anchor, dom0, dp), dom1);
        r.swl = still_water_level(surface_profile(first, cols, dp), r.x_min, r.x_max);
    }
    if (!std::isfinite(r.swl))
        throw RunError(run.part_files().front().string() + ": no fluid in the wave region [" +
                       fmt(r.x_min) + ", " + fmt(r.x_max) + "] m (no still-water level)");
    // Still-water depth at the region's start: sets the crest's search window.
    double h0 = r.swl - bed_elevation(first, r.x_min, dp);
    if (!std::isfinite(h0) || h0 <= 0) h0 = depth > 0 ? depth : r.swl - c.domain.min.z();
    // Tracking (see the header): the crest is first looked for within 4 h0 of the region's
    // start, then within [x_prev - 40 dp, x_prev + v_max dt + 5 dp], v_max = 2 sqrt(2 g h0)
    // (twice the long-wave speed over twice the depth), so that water elsewhere (run-up on
    // the beach, the reflected wave) is never taken for the crest. Behind the crest the
    // water is lower, so the 40 dp back only keep the 4 dp edge guard off the crest.
    const double v_max = 2 * std::sqrt(2 * 9.81 * h0);
    std::optional<double> x_prev;
    double t_prev = 0;
    for (std::size_t k = 0; k < run.part_files().size(); ++k) {
        const Part p = k == 0 ? first : run.read(k);
        r.x_min = region_start(p);
        double w0 = r.x_min, w1 = std::min(x_max, r.x_min + 4 * h0);
        if (x_prev) {
            w0 = std::max(r.x_min, *x_prev - kCapMaxColumns * dp);
            w1 = std::min(x_max, *x_prev + v_max * (p.time - t_prev) + (kCrestHalfWidth + 1) * dp);
        }
        CrestSample s = w1 - w0 > 2 * (kCrestHalfWidth + 1) * dp
                            ? measure_crest(p, dp, anchor, w0, w1, r.swl, 2 * h0)
                            : CrestSample{p.time, {}, {}, {}, {}};
        if (s.x) {
            x_prev = s.x;
            t_prev = p.time;
        }
        r.samples.push_back(s);
    }
    locate_breaking(r, where);
    r.bed_at_xb = bed_elevation(first, r.xb, dp);
    r.breaker_depth = r.swl - r.bed_at_xb;
    return r;
}

void write_breaking_json(std::ostream& os, const BreakingResult& r) {
    auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
    auto opt = [&](const std::optional<double>& x) { return x ? num(*x) : nlohmann::json(nullptr); };
    nlohmann::json j;
    j["criterion"] = r.criterion;
    j["units"] = {{"length", "m"}, {"time", "s"}, {"velocity", "m/s"}};
    j["xb"] = r.xb;
    j["tb"] = r.tb;
    j["breaker_height"] = r.breaker_height;
    j["breaker_depth"] = num(r.breaker_depth);
    j["crest_celerity"] = r.crest_celerity;
    j["crest_velocity"] = r.crest_velocity;
    j["front_vertical"] = r.front_vertical_x
                              ? nlohmann::json{{"x", *r.front_vertical_x}, {"t", *r.front_vertical_t},
                                               {"definition", "first overhang ahead of the crest"}}
                              : nlohmann::json(nullptr);
    j["still_water_level"] = r.swl;
    j["bed_at_xb"] = num(r.bed_at_xb);
    j["wave_region"] = {{"x_min", r.x_min}, {"x_max", r.x_max}};
    nlohmann::json series;
    series["t"] = nlohmann::json::array();
    for (const char* key : {"x_c", "eta_c", "u_c", "c"}) series[key] = nlohmann::json::array();
    for (std::size_t k = 0; k < r.samples.size(); ++k) {
        const auto& s = r.samples[k];
        series["t"].push_back(s.t);
        series["x_c"].push_back(opt(s.x));
        series["eta_c"].push_back(s.top ? num(*s.top - r.swl) : nlohmann::json(nullptr));
        series["u_c"].push_back(opt(s.u));
        series["c"].push_back(opt(r.celerity[k]));
    }
    j["series"] = series;
    os << j.dump(2) << "\n";
}

std::string breaking_summary(const BreakingResult& r) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "breaking (u_c >= c) at x = %.4f m, t = %.4f s: H_b = %.4g m, h_b = %.4g m, "
                  "H_b/h_b = %.3g, c = %.4g m/s, u_c = %.4g m/s",
                  r.xb, r.tb, r.breaker_height, r.breaker_depth, r.breaker_height / r.breaker_depth,
                  r.crest_celerity, r.crest_velocity);
    std::string s = buf;
    if (r.front_vertical_x) {
        std::snprintf(buf, sizeof buf, "; front overhangs at x = %.4f m, t = %.4f s",
                      *r.front_vertical_x, *r.front_vertical_t);
        s += buf;
    } else {
        s += "; front never overhangs";
    }
    return s;
}

}  // namespace surge::post
