// `surge place CASE.xml --mkbound N --slope TOEX,TOEZ,GRADIENT (--x X | --along S) -o OUT.xml`:
// a box-shaped floating body moved onto a slope, its bottom-face centre at a given x or at
// a given distance along the slope from its toe, as `surge campaign` places its boulders
// (boulder_pose: turned by atan(gradient) and lifted dp/2 along the slope's normal, so that
// the body's real surface, dp/2 beyond its particles, rests on the slope's).
#pragma once

#include "surge/campaign/case_xml.hpp"

#include <tinyxml2.h>

#include <optional>
#include <string>

namespace surge::campaign {

struct PlaceRequest {
    int mkbound = 0;
    double toex = 0, toez = 0, gradient = 0;   // slope surface z = toez + gradient (x - toex)
    std::optional<double> x;       // bottom-face centre at this x, or
    std::optional<double> along;   // this far from the toe, measured along the slope
    std::optional<double> y;       // 3-D: the y of the box's centre (required there)
};

struct PlaceResult {
    double x = 0, along = 0;       // where the bottom-face centre went
    double length = 0, width = 0, height = 0;   // the box, from its drawbox
    BoxPose pose;
    int dim = 2;
};

// Replaces the body's drawbox (the only draw command in its setmkbound section, a solid
// box, drawn in its own frame: length along x, height along z) by the same box placed on
// the slope, between matrixsave/matrixreset and matrixload so that what follows is drawn as
// before. InputError (FILE:LINE: <element>: ...) when the body is not a floating of the
// case, is not one solid box, has a given <center> or <inertia> (they would no longer
// match), or would hang over the toe.
PlaceResult place_body(tinyxml2::XMLDocument& doc, const std::string& file, const PlaceRequest& r);

// Reads CASE.xml, places the body and writes OUT.xml (relative file names rewritten for
// OUT's folder, written to a temporary file and renamed). Returns what place_body did.
PlaceResult place_body_file(const std::string& in, const std::string& out, const PlaceRequest& r);

}  // namespace surge::campaign
