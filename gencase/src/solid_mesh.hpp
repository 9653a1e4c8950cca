// Triangle meshes for CaseModel::solids (contact in `surge run`, bodies in post tools):
// the triangle soup of an STL file, and a closed mesh of a prism. Inside tests and
// normals use the shapes helper's shapes (load_stl, make_prism); this only describes them.
#pragma once

#include "surge/gencase/shape.hpp"

#include <string>
#include <vector>

namespace surge::gencase {
// Appends 3 vertices (x, y, z each) and one triangle per facet. Throws RunError when the
// file cannot be read (load_stl has already validated it).
void read_stl_triangles(const std::string& file, const Transform& t, std::vector<double>& vertices,
                        std::vector<int>& triangles);
// The faces of a PLY file (ASCII or binary; faces of any number of corners, cut into
// triangles) appended as for read_stl_triangles, moved by t; an unreadable file, a bad
// face or a surface that is not a manifold is an InputError naming the XML file, its line
// and drawfileply (mesh_ply.cpp). make_mesh_solid then checks the solid as load_stl does.
void read_ply_triangles(const std::string& file, const Transform& t, std::vector<double>& vertices,
                        std::vector<int>& triangles, const std::string& xml_file, int xml_line);
// Closed mesh of the prism `base` (counter-clockwise seen from +axis) extruded by axis:
// vertices base then top, base and top by ear clipping, two triangles per side.
void prism_triangles(const std::vector<Vec3>& base, const Vec3& axis, std::vector<double>& vertices,
                     std::vector<int>& triangles);
}  // namespace surge::gencase
