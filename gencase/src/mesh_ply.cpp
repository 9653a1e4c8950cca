// PLY files for drawfileply (DualSPHysics' GenCase): CGAL's PLY reader (ASCII or binary,
// faces of any number of corners) gives a polygon soup; it is oriented into a mesh whose
// faces are cut into triangles (CGAL's triangulate_faces, right for non-convex faces too),
// then written out as a triangle soup for make_mesh_solid, which checks it as an STL's.
#include "solid_mesh.hpp"
#include "surge/core/errors.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>

#include <filesystem>

namespace surge::gencase {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
namespace PMP = CGAL::Polygon_mesh_processing;
}  // namespace

void read_ply_triangles(const std::string& file, const Transform& t, std::vector<double>& vertices,
                        std::vector<int>& triangles, const std::string& xml_file, int xml_line) {
    auto fail = [&](const std::string& why) {
        throw InputError(xml_file, xml_line, "drawfileply", "PLY file '" + shown(file) + "' " + why);
    };
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) fail("does not exist or is not a file");
    std::vector<Point> points;
    std::vector<std::vector<std::size_t>> faces;
    if (!CGAL::IO::read_PLY(file, points, faces, CGAL::parameters::verbose(false)) || faces.empty())
        fail("could not be read as an ASCII or binary PLY with at least one face");
    for (const Point& p : points)
        if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
            fail("has a vertex that is not a finite coordinate");
    for (const auto& f : faces)
        for (std::size_t v : f)
            if (v >= points.size()) fail("has a face naming vertex " + std::to_string(v) + " of " + std::to_string(points.size()));
    PMP::repair_polygon_soup(points, faces);
    PMP::orient_polygon_soup(points, faces);
    if (!PMP::is_polygon_soup_a_polygon_mesh(faces)) fail("is not a manifold surface");
    Mesh mesh;
    PMP::polygon_soup_to_polygon_mesh(points, faces, mesh);
    if (!PMP::triangulate_faces(mesh)) fail("has a face that cannot be cut into triangles");
    const int base = static_cast<int>(vertices.size() / 3);
    for (auto v : mesh.vertices()) {
        const Point& p = mesh.point(v);
        const Vec3 w = t * Vec3(p.x(), p.y(), p.z());
        vertices.insert(vertices.end(), {w.x(), w.y(), w.z()});
    }
    for (auto f : mesh.faces())
        for (auto v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) triangles.push_back(base + int(v.idx()));
}

}  // namespace surge::gencase
