// Collision shapes grown to the real surface (see floating_geometry.hpp).
#include "surge/solver/bodies/floating_geometry.hpp"

#include "surge/core/errors.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <string>

namespace surge::solver {

CollisionGeometry grown_box(const SolidGeometry& s, double r) {
    CollisionGeometry g;
    g.kind = CollisionGeometry::Kind::Box;
    g.center = s.center;
    g.size = s.size + Vec3::Constant(2 * r);
    g.rotation = s.rotation;
    return g;
}

CollisionGeometry offset_mesh(const SolidGeometry& s, double r) {
    const std::size_t nv = s.vertices.size() / 3, nt = s.triangles.size() / 3;
    if (nv < 4 || nt < 4 || s.vertices.size() % 3 || s.triangles.size() % 3)
        throw RunError("solid of mk " + std::to_string(s.mk) + ": mesh with too few vertices or triangles");
    auto vtx = [&](int i) {
        return Vec3(s.vertices[3 * i], s.vertices[3 * i + 1], s.vertices[3 * i + 2]);
    };
    // Signed volume (divergence theorem) tells the orientation.
    double vol = 0;
    for (std::size_t t = 0; t < nt; ++t)
        vol += vtx(s.triangles[3 * t]).dot(vtx(s.triangles[3 * t + 1]).cross(vtx(s.triangles[3 * t + 2])));
    const double orient = vol < 0 ? -1.0 : 1.0;
    // Distinct unit normals of the faces around each vertex (degenerate faces skipped).
    std::vector<std::vector<Vec3>> planes(nv);
    for (std::size_t t = 0; t < nt; ++t) {
        const int a = s.triangles[3 * t], b = s.triangles[3 * t + 1], c = s.triangles[3 * t + 2];
        if (a < 0 || b < 0 || c < 0 || std::size_t(a) >= nv || std::size_t(b) >= nv || std::size_t(c) >= nv)
            throw RunError("solid of mk " + std::to_string(s.mk) + ": triangle index out of range");
        Vec3 n = (vtx(b) - vtx(a)).cross(vtx(c) - vtx(a));
        const double len = n.norm();
        if (!(len > 0)) continue;
        n *= orient / len;
        for (int v : {a, b, c}) {
            bool seen = false;
            for (const Vec3& m : planes[v]) seen = seen || m.dot(n) > 1 - 1e-9;
            if (!seen) planes[v].push_back(n);
        }
    }
    CollisionGeometry g;
    g.kind = CollisionGeometry::Kind::Mesh;
    g.triangles = s.triangles;
    if (orient < 0)  // ODE wants outward (counter-clockwise seen from outside) triangles
        for (std::size_t t = 0; t < nt; ++t) std::swap(g.triangles[3 * t + 1], g.triangles[3 * t + 2]);
    g.vertices.resize(3 * nv);
    for (std::size_t v = 0; v < nv; ++v) {
        Vec3 d = Vec3::Zero();
        const auto& P = planes[v];
        if (!P.empty()) {
            Eigen::MatrixXd N(P.size(), 3);
            for (std::size_t i = 0; i < P.size(); ++i) N.row(Eigen::Index(i)) = P[i].transpose();
            const Eigen::VectorXd rhs = Eigen::VectorXd::Constant(Eigen::Index(P.size()), r);
            d = N.completeOrthogonalDecomposition().solve(rhs);
        }
        const Vec3 p = vtx(int(v)) + d;
        for (int k = 0; k < 3; ++k) g.vertices[3 * v + k] = p[k];
    }
    return g;
}

CollisionGeometry collision_shape(const SolidGeometry& s, double r) {
    if (s.kind == "box") return grown_box(s, r);
    if (s.kind == "mesh") return offset_mesh(s, r);
    throw RunError("solid of mk " + std::to_string(s.mk) + ": unknown kind '" + s.kind +
                   "' (expected box or mesh)");
}

}  // namespace surge::solver
