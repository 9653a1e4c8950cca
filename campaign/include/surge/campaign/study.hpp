// A study file (docs/campaign.md): which base case, which boulders at which positions on the
// slope, at which scales. Lengths and times are given at scale 1; the campaign scales them.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace surge::campaign {

struct Boulder {
    std::string name;
    double length = 0, width = 0, height = 0;  // L (along the slope), W (across), H, m
    double density = 0;                        // kg/m^3
    double kfric = 0;                          // ODE Coulomb friction coefficient
    double restitution = -1;                   // < 0: not given (the solver's default)
    int line = 0;                              // in the study file, for messages
    // 2-D only: the index of an earlier boulder that differs from this one in W alone. A 2-D
    // case is per metre of width, so this boulder's cases would repeat that one's: they are
    // not run, their rows are copied (docs/campaign.md). -1: none.
    int width_twin_of = -1;
};

struct Study {
    std::filesystem::path file;      // the study file, as given
    std::string name;
    std::filesystem::path basecase;  // absolute (relative in the file: to the study's folder)
    // The breaking-point case's own base (<breaking basecase=.../>): `surge post breaking` is 2-D
    // only, so a 3-D study takes X_b from the 2-D flume. Empty: the base case without bodies.
    std::filesystem::path breaking_basecase;
    int basecase_dim = 2;            // 2 or 3, from the base case's definition pointmin/pointmax
    double toex = 0, toez = 0, gradient = 0;  // slope surface z = toez + gradient (x - toex)
    bool has_ymid = false;
    double ymid = 0;                 // flume's y mid-plane (3-D)
    std::vector<Boulder> boulders;
    bool use_offsets = false;        // positions: X_b + offset (else ratio x X_b)
    std::vector<double> positions;   // the ratios, or the offsets in m at scale 1
    // <positions place="similar">: every scale puts its boulders at S times their scale-1
    // position (X_b of scale 1 x S), so that the particle lattice meets each boulder as at
    // scale 1 and the cases are similar to the particle; default: each scale's own X_b.
    bool place_similar = false;
    std::vector<double> scales;
    double breaking_tmax = -1, boulder_tmax = -1;  // s at scale 1; < 0: the case's TimeMax
    // s at scale 1; > 0: a boulder still moving at the end of its run is run on (a restart),
    // 1 s x sqrt(S) at a time, until it stops or this time. < 0: not given.
    double settle_tmax = -1;
    int threads = 0;                 // threads per case; 0: not given
    double dp = -1;                  // m at scale 1; < 0: the base case's own dp
    // Where the results page goes (<report page=.../>, absolute); empty: DIR/study.md.
    std::filesystem::path report_page;
    // <convergence>: the same study for a subset of its boulders, positions and scales on
    // another base case (a finer dp), run after it into DIR/convergence and compared case
    // by case on the page. Null: none.
    std::shared_ptr<const Study> convergence;
    std::vector<std::string> warnings;  // FILE:LINE: <element>: warning: ..., for the user
};

// Reads and checks a study file; InputError "FILE:LINE: <element>: message" on bad input.
Study read_study(const std::filesystem::path& file);

// The part of a study that --part names: "" the study itself, "convergence" its
// <convergence> study (InputError when it has none).
const Study& study_part(const Study& s, const std::string& part);
inline constexpr const char* kConvergencePart = "convergence";

// Number formatting shared by folder names and messages: shortest round-trip-ish (%.10g).
std::string format_number(double v);

}  // namespace surge::campaign
