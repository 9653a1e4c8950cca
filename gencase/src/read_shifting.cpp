// execution/special/shifting (DualSPHysics' _FmtXML_Shifting.xml, its JSphShifting):
//   <mode value="0..3"/> <coefficient value="-2"/> <fsthreshold value="0"/>
//   <shiftingzone> <posref/> (<size/> | <vecx/> <vecy/> <vecz/>)
//                  [<rotateaxis angle anglesunits><point1/><point2/></rotateaxis>] </shiftingzone>
// The section sets Shifting, ShiftCoef and ShiftTFS as the parameters of the same names
// would, and wins over them (a note says so when both are given); its zones restrict the
// shifting to the fluid inside them (terms/shifting_zones.hpp). As in DualSPHysics, with
// mode 0 the rest of the section is not read.
#include "case_reader.hpp"

#include <Eigen/Geometry>

#include <cctype>
#include <cmath>
#include <cstdio>

namespace surge::gencase {
using namespace xml;

namespace {
// The zone's rotation about the axis through point1 and point2, applied to its corner and
// edges as DualSPHysics applies it (JMatrix4::MatrixRot(angle, point1, point2)): a positive
// angle turns clockwise seen looking from point1 towards point2, i.e. by -angle about
// point2 - point1 by the right-hand rule (its MatrixRotY(a) is MatrixRot(a, 0, -y)).
void rotate_zone(CaseXml& x, const Elem* r, ShiftingZone& z) {
    const double angle = req_double(x.ctx, r, "angle");
    std::string units = attr_str(r, "anglesunits");
    for (char& c : units) c = char(std::tolower(static_cast<unsigned char>(c)));   // as DualSPHysics
    if (units != "degrees" && units != "radians")
        fail(x.ctx, r, "anglesunits=\"" + shown(units, 20) + "\" (expected degrees or radians, as DualSPHysics asks)");
    at_most_once(x.ctx, r, {"point1", "point2"});
    for_children(x.ctx, r, {"point1", "point2"}, [](const Elem*) {});
    const Vec3 p1 = req_vec3(x.ctx, req_child(x.ctx, r, "point1")), p2 = req_vec3(x.ctx, req_child(x.ctx, r, "point2"));
    if ((p2 - p1).norm() == 0) fail(x.ctx, r, "point1 and point2 are the same point (expected the rotation axis)");
    const double rad = units == "degrees" ? angle * M_PI / 180 : angle;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(-rad, (p2 - p1).normalized()).toRotationMatrix();
    z.origin = p1 + R * (z.origin - p1);
    z.ex = R * z.ex, z.ey = R * z.ey, z.ez = R * z.ez;
}

ShiftingZone read_zone(CaseXml& x, const Elem* e, int dim) {
    ShiftingZone z;
    const bool by_size = child(e, "size") != nullptr;
    if (by_size) {   // as DualSPHysics: size, or the three edge vectors
        at_most_once(x.ctx, e, {"posref", "size", "rotateaxis"});
        for_children(x.ctx, e, {"posref", "size", "rotateaxis"}, [](const Elem*) {});
    } else {
        at_most_once(x.ctx, e, {"posref", "vecx", "vecy", "vecz", "rotateaxis"});
        for_children(x.ctx, e, {"posref", "vecx", "vecy", "vecz", "rotateaxis"}, [](const Elem*) {});
    }
    z.origin = req_vec3(x.ctx, req_child(x.ctx, e, "posref"));
    if (by_size) {
        const Vec3 s = req_vec3(x.ctx, req_child(x.ctx, e, "size"));
        z.ex = Vec3(s.x(), 0, 0), z.ey = Vec3(0, s.y(), 0), z.ez = Vec3(0, 0, s.z());
    } else {
        z.ex = req_vec3(x.ctx, req_child(x.ctx, e, "vecx"));
        z.ey = req_vec3(x.ctx, req_child(x.ctx, e, "vecy"));
        z.ez = req_vec3(x.ctx, req_child(x.ctx, e, "vecz"));
    }
    if (const Elem* r = child(e, "rotateaxis"); r && attr_double(x.ctx, r, "angle", 0) != 0) rotate_zone(x, r, z);
    // A flat zone holds no particle: it is a typo (in 2-D the x-z extent counts).
    Eigen::Matrix3d m;
    m << z.ex, z.ey, z.ez;
    const double volume = dim == 2 ? std::fabs(z.ex.x() * z.ez.z() - z.ex.z() * z.ez.x()) : std::fabs(m.determinant());
    if (!(volume > 0))
        fail(x.ctx, e, std::string("the zone is flat (") + (dim == 2 ? "its x-z area" : "its volume") +
                           " is 0; expected a size, or vecx, vecy and vecz, that span it)");
    return z;
}
}  // namespace

void read_shifting(CaseXml& x, const Elem* e, CaseModel& m) {
    if (!attr_bool(x.ctx, e, "active", true)) return;
    const Elem* mode = req_child(x.ctx, e, "mode");
    const int v = attr_int(x.ctx, mode, "value", -1);
    if (v < 0 || v > 3)
        fail(x.ctx, mode, "mode value=\"" + shown(attr_str(mode, "value"), 20) +
                              "\" (expected 0 none, 1 ignore boundary, 2 ignore fixed or 3 full)");
    Parameters& p = m.parameters;
    const std::string here = "special <shifting> (line " + std::to_string(e->GetLineNum()) + "): ";
    // As DualSPHysics 5.4 ("Shifting is defined several times"): a shifting switched on by the
    // parameter and by the section is refused; a parameter Shifting 0 gives way, with a note.
    if (x.shifting_parameter && p.shifting != 0)
        fail(x.ctx, e, "shifting is defined twice, by the parameter Shifting " + std::to_string(p.shifting) + " (line " +
                           std::to_string(x.shifting_parameter->GetLineNum()) +
                           ") and by this section (expected one of them, as DualSPHysics asks)");
    if (x.shifting_parameter && p.shifting != v)
        x.notes.push_back(here + "mode " + std::to_string(v) + " replaces the parameter Shifting " + std::to_string(p.shifting));
    p.shifting = v;
    if (v == 0) return;   // DualSPHysics reads no further
    at_most_once(x.ctx, e, {"mode", "coefficient", "fsthreshold"});
    for_children(x.ctx, e, {"mode", "coefficient", "fsthreshold", "shiftingzone"}, [&](const Elem* k) {
        const std::string n = k->Name();
        if (n == "coefficient") p.shift_coef = value_of(x.ctx, k);
        else if (n == "fsthreshold") {
            p.shift_tfs = value_of(x.ctx, k);
            if (!(p.shift_tfs >= 0 && p.shift_tfs < m.dim))
                fail(x.ctx, k, "fsthreshold must be 0 (none) or below the dimension " + std::to_string(m.dim) +
                                   (m.dim == 2 ? " (typically 1.5 in 2-D)" : " (typically 2.75 in 3-D)"));
        } else if (n == "shiftingzone") {
            if (attr_bool(x.ctx, k, "active", true)) p.shifting_zones.push_back(read_zone(x, k, m.dim));
        }
    });
    if (!child(e, "coefficient")) p.shift_coef = -2;   // the section's defaults, not the parameters'
    if (!child(e, "fsthreshold")) p.shift_tfs = 0;
    auto replaced = [&](const Elem* param, const char* key, const char* own, double value) {
        char v[32];
        std::snprintf(v, sizeof v, "%g", value);
        if (param)
            x.notes.push_back(here + own + " " + v + " replaces the parameter " + key + " (line " +
                              std::to_string(param->GetLineNum()) + ")");
    };
    replaced(x.shiftcoef_parameter, "ShiftCoef", "coefficient", p.shift_coef);
    replaced(x.shifttfs_parameter, "ShiftTFS", "fsthreshold", p.shift_tfs);
}

}  // namespace surge::gencase
