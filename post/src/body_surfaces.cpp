#include "surge/post/body_surfaces.hpp"

#include "surge/core/errors.hpp"
#include "surge/solver/bodies/floating_geometry.hpp"

#include <Eigen/Dense>

namespace surge::post {

namespace {

// The 8 corners and 6 outward-wound quads of a box (centre, full size, rotation).
void add_box(BodySurface& s, const Vec3& c, const Vec3& size, const Eigen::Matrix3d& R) {
    for (int k = 0; k < 8; ++k) {
        const Eigen::Vector3d local((k & 1 ? 0.5 : -0.5) * size.x(), (k & 2 ? 0.5 : -0.5) * size.y(),
                                    (k & 4 ? 0.5 : -0.5) * size.z());
        s.vertices.push_back(c + R * local);
    }
    s.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
}

}  // namespace

std::vector<BodySurface> body_surfaces(const CaseModel& model) {
    std::vector<BodySurface> out;
    for (const FloatingBody& b : model.floatings) {
        BodySurface s;
        s.mk = model.mkboundfirst + b.mkbound;
        const SolidGeometry* solid = nullptr;
        for (const auto& g : model.solids)
            if (g.mk == s.mk) solid = &g;
        const auto& p = model.particles;
        double y_mean = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (p.type[i] != ParticleType::Floating || p.mk[i] != s.mk) continue;
            s.particle_ids.push_back(p.id[i]);
            s.particles0.push_back(p.position(i));
            y_mean += p.pos[3 * i + 1];
        }
        if (s.particle_ids.empty())
            throw RunError("floating body mkbound " + std::to_string(b.mkbound) + ": no particles in case.h5");
        y_mean /= double(s.particle_ids.size());
        solver::CollisionGeometry g;
        if (solid) {
            g = solver::collision_shape(*solid, 0.5 * model.dp);
        } else if (b.shape == "box" && b.box_size.minCoeff() > 0) {
            SolidGeometry box;
            box.center = b.box_center;
            box.size = b.box_size;
            box.rotation = b.box_rotation;
            g = solver::grown_box(box, 0.5 * model.dp);
        } else {
            throw RunError("floating body mkbound " + std::to_string(b.mkbound) +
                           ": no solid recorded in case.h5 (regenerate the case)");
        }
        if (g.kind == solver::CollisionGeometry::Kind::Box) {
            Vec3 size = g.size, c = g.center;
            if (model.dim == 2) {   // drawn across all y: show it as a slab dp thick
                size.y() = model.dp;
                c.y() = y_mean;
            }
            add_box(s, c, size, g.rotation);
        } else {
            for (std::size_t k = 0; k + 2 < g.vertices.size(); k += 3)
                s.vertices.emplace_back(g.vertices[k], g.vertices[k + 1], g.vertices[k + 2]);
            for (std::size_t k = 0; k + 2 < g.triangles.size(); k += 3)
                s.faces.push_back({g.triangles[k], g.triangles[k + 1], g.triangles[k + 2]});
        }
        out.push_back(std::move(s));
    }
    return out;
}

Eigen::Isometry3d body_pose(const BodySurface& body, const Part& part,
                            const std::map<std::uint32_t, std::size_t>& index_of_id) {
    std::vector<Eigen::Vector3d> from, to;
    for (std::size_t k = 0; k < body.particle_ids.size(); ++k) {
        const auto it = index_of_id.find(body.particle_ids[k]);
        if (it == index_of_id.end()) continue;
        from.push_back(body.particles0[k]);
        const double* r = &part.pos[3 * it->second];
        to.emplace_back(r[0], r[1], r[2]);
    }
    if (from.size() < 3)
        throw RunError(part.file.string() + ": floating body mk " + std::to_string(body.mk) +
                       " has fewer than 3 particles in this part file");
    // Umeyama's closed form: centroids, the cross-covariance's SVD, a reflection guard. Eigen's
    // umeyama() needs a full-rank 3-D cloud; a 2-D body lies in a plane (rank 2), where the
    // guard below picks the proper rotation all the same.
    Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < from.size(); ++k) {
        ca += from[k];
        cb += to[k];
    }
    ca /= double(from.size());
    cb /= double(to.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (std::size_t k = 0; k < from.size(); ++k) cov += (to[k] - cb) * (from[k] - ca).transpose();
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
    if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) S(2, 2) = -1;
    const Eigen::Matrix3d R = svd.matrixU() * S * svd.matrixV().transpose();
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = R;
    T.translation() = cb - R * ca;
    return T;
}

VtkPolygons bodies_at(const std::vector<BodySurface>& bodies, const Part& part) {
    std::map<std::uint32_t, std::size_t> index_of_id;
    for (std::size_t i = 0; i < part.size(); ++i)
        if (part.type[i] == ParticleType::Floating) index_of_id[part.id[i]] = i;
    VtkPolygons out;
    out.cell_fields.push_back({"Mk", {}});
    for (const BodySurface& b : bodies) {
        const Eigen::Isometry3d T = body_pose(b, part, index_of_id);
        const auto base = static_cast<std::int32_t>(out.points.size() / 3);
        for (const auto& v : b.vertices) {
            const Eigen::Vector3d w = T * v;
            out.points.insert(out.points.end(), {w.x(), w.y(), w.z()});
        }
        for (auto f : b.faces) {
            for (auto& k : f) k += base;
            out.polygons.push_back(std::move(f));
            out.cell_fields[0].second.push_back(b.mk);
        }
    }
    return out;
}

}  // namespace surge::post
