// drawprism in setdrawmode face: its faces as GenCase numbers them for `mask`, and the side
// its boundary layers go. GenCase draws one layer, at each face the mask leaves. Surge draws
// n layers (mDBC and DBC need the kernel's reach: default_layers) and puts the n - 1 more on
// the dry side, decided once every drawing and fill is done: outside the prism when the
// water is inside it (a flume drawn the DualSPHysics way, its polygon the wet region),
// inside it otherwise (a beach or an obstacle drawn as a solid). docs/gencase.md.
#pragma once

#include "commands.hpp"
#include "draw.hpp"
#include "shape_geometry.hpp"

#include <limits>

namespace surge::gencase {

// Orders a polygon counter-clockwise seen from +axis, as make_prism expects.
void orient_ccw(std::vector<Vec3>& poly, const Vec3& axis);

// A polygon and the vector it is extruded by (counter-clockwise seen from +axis).
struct PrismSpec {
    std::vector<Vec3> base;
    Vec3 axis;
};

// The faces of a straight prism in world coordinates (2-D cases: the base about the case's
// plane, unit width along y). Face numbers as GenCase's mask: 1 the base polygon (the first
// n points), 2 the top, 2 + i the side from point i to point i + 1 (point n + 1 = point 1).
class PrismFaces {
public:
    // base in the order written; hidden: the face numbers the mask lists (1 .. n + 2).
    PrismFaces(std::vector<Vec3> base, const Vec3& axis, bool planar, const std::vector<int>& hidden);
    // Does the step from an inside lattice point to its outside neighbour leave through a
    // drawn face? The first face it crosses decides (at an edge: drawn if either is).
    bool visible_step(const Vec3& inside, const Vec3& outside, double eps) const;
    // The face the step from an inside lattice point to its outside neighbour leaves
    // through (the first it crosses): the inside point's depth under its plane (>= 0), or
    // infinity when that face is hidden or the step crosses none.
    double depth_under_crossed_face(const Vec3& inside, const Vec3& outside, double eps) const;
    // Prisms covering `depth` outside each drawn face: a slab per face, a mitred block at
    // each convex edge between drawn sides, the sides' slabs reaching over the drawn caps'.
    std::vector<PrismSpec> outer_slabs(double depth) const;
    bool planar() const { return planar_; }

private:
    // fn(face, t, depth) for each face whose plane the step p -> q leaves through at p + t (q -
    // p) inside the face polygon; depth: p's distance under that plane.
    template <class Fn>
    void for_each_exit(const Vec3& p, const Vec3& q, double eps, Fn&& fn) const;
    std::vector<Vec3> base_;          // counter-clockwise seen from +axis
    Vec3 axis_;
    bool planar_;
    std::vector<Vec3> side_normal_;   // outward, per edge base_[i] -> base_[i + 1]
    std::vector<bool> side_hidden_;
    bool cap_hidden_[2] = {false, false};
    std::vector<detail::Face> faces_;  // sides, then the caps (3-D)
    std::vector<bool> face_hidden_;
};

// A face-mode prism drawn with its surface layer only, waiting for the water.
struct FaceShell {
    Pen pen;
    int layers = 1;
    int line = 0;                     // of the drawprism, for the note
    ShapePtr solid;                   // the prism
    PrismFaces faces;
    std::vector<std::size_t> surface, inner;  // draw_face_layers
    std::vector<std::pair<Cell, std::uint16_t>> inner_before;  // what inner held when drawn
    std::size_t solid_record = std::numeric_limits<std::size_t>::max();  // in Geometry::solids
};

// Draws the shell's n - 1 further layers on its dry side: inside (where no later drawing
// changed the points) unless water touches the surface layer from inside and none from
// outside; then outside, into void points only, and the prism's wall solid and contact mesh
// become the slabs outside its drawn faces. Returns true when the layers went outside.
bool finish_face_shell(Lattice& lat, Geometry& geo, const FaceShell& s);

}  // namespace surge::gencase
