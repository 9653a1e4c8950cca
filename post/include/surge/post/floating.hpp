// `surge post floating CASEDIR [-o FILE.csv]`: how each floating body moved, from
// CASEDIR/out/floating.csv (written by `surge run` every TimeOut).
//
// Per body: its mkbound and name (execution/special/chrono bodyfloating@id, from case.h5),
// initial and final centre, displacement along x and in total (|c_end - c_0|), maximum
// speed |v_c|, maximum rotation from the initial orientation (angle of q_0^-1 q, degrees),
// the speed at the last output, and the transport mode:
//   none               total displacement < dp/2 and rotation < 5 deg (below what the
//                      particle resolution can show);
//   rolling/overturned maximum rotation >= 45 deg (a box resting on a face that has
//                      turned past 45 deg has gone over its edge, it does not rock back);
//   sliding            otherwise (moved, without turning over).
// A body whose speed at the last output is above `moving_speed` (default 1 mm/s, the slip
// speed below which ODE's contacts use the static friction Sfric) is still moving: its
// displacement is not final, and the summary says so.
// dp comes from CASEDIR/case.h5 (the `dp` argument overrides it when > 0).
#pragma once

#include <filesystem>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace surge::post {

constexpr double kStillMovingSpeed = 1e-3;   // m/s

struct FloatingSummary {
    int mk = 0, mkbound = 0;
    std::string name;            // empty when the XML gives none
    double c0[3] = {0, 0, 0}, c1[3] = {0, 0, 0};
    double t0 = 0, t1 = 0;
    double dx = 0, distance = 0;
    double max_speed = 0;
    double max_rotation_deg = 0;
    double final_speed = 0;
    bool still_moving = false;
    std::string mode;
};

// Reads a floating.csv (InputError naming the file and line when malformed, RunError when
// it has no rows). names: body name by mkbound.
std::vector<FloatingSummary> summarize_floating_csv(const std::filesystem::path& csv, double dp,
                                                    double moving_speed = kStillMovingSpeed,
                                                    const std::map<int, std::string>& names = {});
// The case's floating.csv, with dp and names from case.h5; RunError when the case has no
// floating bodies.
std::vector<FloatingSummary> summarize_floating(const std::filesystem::path& casedir, double dp = 0,
                                                double moving_speed = kStillMovingSpeed);
std::string transport_mode(double distance, double max_rotation_deg, double dp);
// "B111 (mkbound 20)", or "mkbound 20" without a name.
std::string body_label(const FloatingSummary& b);
// One line per body still moving at the last output.
std::vector<std::string> still_moving_warnings(const std::vector<FloatingSummary>& s,
                                               double moving_speed);
void write_floating_summary(std::ostream& os, const std::vector<FloatingSummary>& s);

}  // namespace surge::post
