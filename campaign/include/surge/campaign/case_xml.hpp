// The case files of a campaign, made from the (scaled) base case: without its floating bodies
// (the breaking-point case), or with one boulder resting on the slope (a boulder case).
#pragma once

#include "surge/campaign/study.hpp"

#include <tinyxml2.h>

#include <string>
#include <vector>

namespace surge::campaign {

// A boulder placed on the slope surface z = toez + gradient (x - toex) (all at the case's
// scale), bottom-face centre at x = xb0.
struct Placement {
    Boulder boulder;        // dimensions at scale 1
    double scale = 1;       // lengths x scale, mass x scale^dim
    double xb0 = 0;         // m, at the case's scale
    double toex = 0, toez = 0, gradient = 0;  // at the case's scale
    int dim = 2;
    double ymid = 0;        // 3-D: the box is centred on this y
    double dp = 0;          // the case's particle spacing (the body's real surface is dp/2 out)
};

// What add_boulder draws: the GenCase move/rotate of the box and its mass.
struct BoxPose {
    double move[3] = {0, 0, 0};  // the bottom-face centre of the box's particles
    double angle_deg = 0;        // rotate ang about +y (negative for a slope rising along +x)
    double point[3] = {0, 0, 0}, size[3] = {0, 0, 0};  // drawbox in the box's own frame
    double mass = 0;             // kg (2-D: kg per metre of width)
};
BoxPose boulder_pose(const Placement& p);

// Removes every casedef/floatings body: its drawing commands in the mainlist (the setmkbound
// and the draw/fill commands up to the next setmk*), the <floatings> element and the chrono
// bodyfloating entries of its mkbound. Transform commands are kept so that what follows is
// drawn as before. Returns the mkbounds removed. file names the document in messages.
std::vector<int> strip_floating_bodies(tinyxml2::XMLDocument& doc, const std::string& file);

// casedef/geometry/definition@dp.
double case_dp(const tinyxml2::XMLDocument& doc, const std::string& file);

// Draws the boulder (before the first setmkfluid of the mainlist, so the fluid fill leaves its
// volume out), adds its <floating>, friction property and chrono bodyfloating. mkbound: the
// first of `free_mk` if given, else one above the highest setmkbound. Returns the mkbound.
int add_boulder(tinyxml2::XMLDocument& doc, const std::string& file, const Placement& p,
                const std::vector<int>& free_mk);

}  // namespace surge::campaign
