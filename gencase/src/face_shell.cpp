#include "face_shell.hpp"

#include "solid_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace surge::gencase {

namespace {
Vec3 newell(const std::vector<Vec3>& poly) {
    Vec3 nrm = Vec3::Zero();
    for (std::size_t i = 0; i < poly.size(); ++i) nrm += poly[i].cross(poly[(i + 1) % poly.size()]);
    return nrm;
}
}  // namespace

void orient_ccw(std::vector<Vec3>& poly, const Vec3& axis) {
    if (newell(poly).dot(axis) < 0) std::reverse(poly.begin(), poly.end());
}

PrismFaces::PrismFaces(std::vector<Vec3> base, const Vec3& axis, bool planar, const std::vector<int>& hidden)
    : base_(std::move(base)), axis_(axis), planar_(planar) {
    const std::size_t n = base_.size();
    auto is_hidden = [&](int face) { return std::find(hidden.begin(), hidden.end(), face) != hidden.end(); };
    cap_hidden_[0] = is_hidden(1);
    cap_hidden_[1] = is_hidden(2);
    const bool reversed = newell(base_).dot(axis_) < 0;
    if (reversed) std::reverse(base_.begin(), base_.end());
    for (std::size_t j = 0; j < n; ++j) {
        // Edge j of the oriented polygon is the written edge u (from point u + 1 to u + 2).
        const std::size_t u = reversed ? (2 * n - 2 - j) % n : j;
        side_hidden_.push_back(is_hidden(static_cast<int>(u) + 3));
        const Vec3 a = base_[j], b = base_[(j + 1) % n];
        side_normal_.push_back((b - a).cross(axis_).normalized());
        faces_.emplace_back(std::vector<Vec3>{a, b, b + axis_, a + axis_}, side_normal_.back());
        face_hidden_.push_back(side_hidden_.back());
    }
    if (!planar_) {
        const Vec3 nb = axis_.normalized();
        faces_.emplace_back(std::vector<Vec3>(base_.rbegin(), base_.rend()), -nb);
        face_hidden_.push_back(cap_hidden_[0]);
        std::vector<Vec3> top;
        for (const Vec3& b : base_) top.push_back(b + axis_);
        faces_.emplace_back(top, nb);
        face_hidden_.push_back(cap_hidden_[1]);
    }
}

template <class Fn>
void PrismFaces::for_each_exit(const Vec3& p, const Vec3& q, double eps, Fn&& fn) const {
    for (std::size_t f = 0; f < faces_.size(); ++f) {
        const detail::Face& face = faces_[f];
        const double sp = face.normal.dot(p - face.verts[0]), sq = face.normal.dot(q - face.verts[0]);
        if (sp > eps || sq <= eps) continue;  // the step does not go out through this plane
        const double t = std::clamp(-sp / (sq - sp), 0.0, 1.0);
        if (face.foot_inside(p + t * (q - p), eps)) fn(f, t, std::max(-sp, 0.0));
    }
}

bool PrismFaces::visible_step(const Vec3& p, const Vec3& q, double eps) const {
    double tmin = std::numeric_limits<double>::infinity();
    bool crossed = false, visible = false;
    for_each_exit(p, q, eps, [&](std::size_t f, double t, double) {
        if (t < tmin - 1e-9) tmin = t, visible = !face_hidden_[f];
        else if (t <= tmin + 1e-9) visible = visible || !face_hidden_[f];
        crossed = true;
    });
    return !crossed || visible;  // no face found (rounding): drawn, as without a mask
}

double PrismFaces::depth_under_crossed_face(const Vec3& p, const Vec3& q, double eps) const {
    double tmin = std::numeric_limits<double>::infinity(), depth = tmin;
    for_each_exit(p, q, eps, [&](std::size_t f, double t, double d) {
        if (t >= tmin) return;
        tmin = t;
        depth = face_hidden_[f] ? std::numeric_limits<double>::infinity() : d;
    });
    return depth;
}

std::vector<PrismSpec> PrismFaces::outer_slabs(double depth) const {
    std::vector<PrismSpec> out;
    const std::size_t n = base_.size();
    const Vec3 au = axis_.normalized();
    const double lo = planar_ || cap_hidden_[0] ? 0 : depth, hi = planar_ || cap_hidden_[1] ? 0 : depth;
    auto add = [&](std::vector<Vec3> poly, double below, double above) {
        for (Vec3& v : poly) v -= below * au;
        const Vec3 ax = axis_ + (below + above) * au;
        orient_ccw(poly, ax);
        out.push_back({std::move(poly), ax});
    };
    for (std::size_t j = 0; j < n; ++j) {
        if (side_hidden_[j]) continue;
        const Vec3 a = base_[j], b = base_[(j + 1) % n], d = depth * side_normal_[j];
        add({a, b, b + d, a + d}, lo, hi);
    }
    for (std::size_t j = 0; j < n; ++j) {
        const std::size_t i = (j + n - 1) % n;  // the edge before vertex j
        if (side_hidden_[i] || side_hidden_[j]) continue;
        const Vec3 &ni = side_normal_[i], &nj = side_normal_[j];
        const Vec3 ei = base_[j] - base_[i], ej = base_[(j + 1) % n] - base_[j];
        if (ei.cross(ej).dot(axis_) <= 0 || ni.cross(nj).norm() < 1e-9) continue;  // concave or straight
        const Vec3 v = base_[j];
        add({v, v + depth * ni, v + depth * (ni + nj), v + depth * nj}, lo, hi);
    }
    if (!planar_) {
        std::vector<Vec3> top;
        for (const Vec3& b : base_) top.push_back(b + axis_);
        if (!cap_hidden_[0]) {
            std::vector<Vec3> below = base_;
            for (Vec3& v : below) v -= depth * au;
            out.push_back({below, depth * au});
        }
        if (!cap_hidden_[1]) out.push_back({top, depth * au});
    }
    return out;
}

namespace {
ShapePtr slab_shape(const PrismSpec& s, bool planar) {
    return make_prism(s.base, s.axis, Transform::Identity(), planar);
}
}  // namespace

bool finish_face_shell(Lattice& lat, Geometry& geo, const FaceShell& s) {
    const double dp = lat.dp(), tol = 1e-6 * dp;
    // Which side the water is on: fluid neighbours of the surface layer, inside or outside.
    std::size_t wet_in = 0, wet_out = 0;
    const auto& dims = lat.dims();
    for (std::size_t idx : s.surface) {
        if (lat.kind[idx] != s.pen.kind || lat.mk[idx] != s.pen.mk) continue;
        const auto c = lat.ijk(idx);
        for (int a = 0; a < 3; ++a) {
            if (lat.planar() && a == 1) continue;
            for (int d = -1; d <= 1; d += 2) {
                auto q = c;
                q[a] += d;
                if (q[a] < 0 || q[a] >= dims[a]) continue;
                const std::size_t qi = lat.index(q[0], q[1], q[2]);
                if (lat.kind[qi] != Cell::Fluid) continue;
                ++(s.solid->contains(lat.position(qi), tol) ? wet_in : wet_out);
            }
        }
    }
    if (wet_in == 0 || wet_out > 0) {
        for (std::size_t k = 0; k < s.inner.size(); ++k) {
            const std::size_t idx = s.inner[k];
            if (lat.kind[idx] != s.inner_before[k].first || lat.mk[idx] != s.inner_before[k].second) continue;
            lat.kind[idx] = s.pen.kind;
            lat.mk[idx] = s.pen.mk;
        }
        return false;
    }
    const bool planar = s.faces.planar();
    // The layer at a face is the lattice points nearest it, within dp/2 (Surge's reading of
    // GenCase's one layer per face). draw_face_layers took the points first inside each
    // face: on a face that is no lattice plane (a beach) they stand up to dp above it, dp/2
    // on average, and the water would lose half a cell per dp of such face (1.2 % of a
    // flume with a 1:10 beach over a ninth of its length). So a surface point more than
    // dp/2 under the drawn face that its step out of the prism crosses, along an axis, and
    // whose neighbour the other way is water, becomes water of that mk; the slabs below
    // then put the wall on the face's other side, where the points nearest the face are.
    // With one layer there are no slabs to do that: the layer stays.
    if (s.layers > 1)
        for (std::size_t idx : s.surface) {
            if (lat.kind[idx] != s.pen.kind || lat.mk[idx] != s.pen.mk) continue;
            const Vec3 p = lat.position(idx);
            const auto c = lat.ijk(idx);
            bool near = false;           // within dp/2 of a face one of its steps crosses
            std::size_t water = SIZE_MAX;   // the water across from a face it is deeper under
            for (int a = 0; a < 3; ++a) {
                if (planar && a == 1) continue;
                for (int d = -1; d <= 1; d += 2) {
                    auto out = c, in = c;
                    out[a] += d;
                    in[a] -= d;
                    if (out[a] < 0 || out[a] >= dims[a]) continue;
                    const std::size_t oi = lat.index(out[0], out[1], out[2]);
                    if (s.solid->contains(lat.position(oi), tol)) continue;   // not a step out of the prism
                    const double depth = s.faces.depth_under_crossed_face(p, lat.position(oi), tol);
                    if (!std::isfinite(depth)) continue;                        // out through a hidden face
                    if (!(depth > 0.5 * dp + tol)) {
                        near = true;
                        continue;
                    }
                    if (in[a] < 0 || in[a] >= dims[a]) continue;
                    const std::size_t ii = lat.index(in[0], in[1], in[2]);
                    if (lat.kind[ii] == Cell::Fluid) water = ii;
                }
            }
            if (near || water == SIZE_MAX) continue;
            lat.kind[idx] = Cell::Fluid;
            lat.mk[idx] = lat.mk[water];
        }
    // Layers 1 .. n-1 outwards: the lattice planes within half a spacing (less a hair) of
    // the offsets, as the face-list slabs of a drawbox take them.
    if (s.layers > 1)
        for (const PrismSpec& slab : s.faces.outer_slabs((s.layers - 1 + 0.4995) * dp))
            draw_into_void(lat, *slab_shape(slab, planar), s.pen);
    // The wall is now outside the prism: its solids for the normals reach
    // (2 vmax - vmin + 3) dp out, as a drawbox face list's (commands.cpp).
    auto& walls = geo.wall_solids[s.pen.mk];
    walls.erase(std::remove(walls.begin(), walls.end(), s.solid), walls.end());
    const std::vector<PrismSpec> far = s.faces.outer_slabs((2.0 * (s.layers - 1) + 3) * dp);
    std::vector<SolidGeometry> meshes;
    for (const PrismSpec& slab : far) {
        walls.push_back(slab_shape(slab, planar));
        SolidGeometry g;
        g.mk = s.pen.mk;
        g.kind = "mesh";
        prism_triangles(slab.base, slab.axis, g.vertices, g.triangles);
        meshes.push_back(std::move(g));
    }
    if (s.solid_record < geo.solids.size() && !meshes.empty()) {
        geo.solids[s.solid_record] = meshes.front();
        geo.solids.insert(geo.solids.end(), meshes.begin() + 1, meshes.end());
    }
    return true;
}

}  // namespace surge::gencase
