// `surge post breaking`: the incipient breaking point of a solitary wave on a beach, from
// the part files of a 2-D run (x-z plane) without floating bodies (issue 7).
//
// Per part file:
//  1. Profile (surface_profile): the fluid is binned along x in columns of width dp,
//     centred on the particle lattice's columns (edges at pointref.x + dp/2 + i dp; with
//     edges on the lattice a column would hold two lattice columns or none); the top of a
//     column is its highest fluid particle that has another fluid particle within 1.5 dp
//     (a lone droplet is not the surface), plus dp/2 (the particle's own extent, as a wall
//     surface lies dp/2 beyond its outer particles). This is O(N) per part. We did not use
//     MeasureTool's kernel-sum elevation (solver/gauge_math.hpp) for it: one vertical line
//     per dp over 2.5 m sampled every dp/4 is ~1000 lines x 300 samples x ~20 neighbours =
//     6e6 kernel evaluations per part, 2e9 for a 300-part run (minutes, not seconds), and a
//     single-valued kernel-sum elevation hides the overhang of the cross-check below, which
//     needs the particles anyway. The two agree to a fraction of dp on a smooth surface,
//     and the still-water level (the first part's profile) is subtracted from every
//     elevation reported, which removes their common offset.
//  2. Crest (find_crest): the highest column top in the search window. The crest of a
//     solitary wave is flat (H sech^2 drops by dp/2 only ~7 dp either side of the top at
//     H = 10 dp), so the highest column alone wanders by several dp between outputs; its
//     position is refined by the vertex of the least-squares parabola through the crest's
//     cap, the contiguous columns at least 0.8 as high above the still water (~32 columns in
//     the founding flume), which averages the particle-level noise (~dp/4 per column) to
//     ~0.6 mm. A maximum closer than 4 dp to an end of the window, or less than 2 dp above
//     the still water, is not a crest (while the wave enters the region its highest point
//     sits on the region's edge and does not move with the wave).
//     Window (find_breaking): the crest is tracked. It is first looked for within 4 h0 of
//     the region's start (h0: still-water depth there), then within [x_prev - 40 dp,
//     x_prev + v_max dt + 5 dp] of the previous crest, v_max = 2 sqrt(2 g h0). Without it,
//     water elsewhere is taken for the crest: in the founding flume a thin jet runs up the
//     beach from the still-water shoreline at t ~ 0.3 s, long before the wave arrives.
//  3. Crest particle velocity (crest_velocity): the largest horizontal velocity vx of the
//     fluid particles within 2 dp of the crest's top particle: the top particle and its
//     first ring of neighbours. Under a crest vx grows towards the surface, so the largest
//     is the surface particle's, the one the criterion speaks of; a wider ring would add
//     deeper, slower water, a single particle would carry its own SPH noise alone.
// Over the outputs:
//  4. Celerity (crest_celerity): c(t_k) = dx_c/dt as the least-squares slope of x_c over
//     the 2m+1 = 11 outputs t_{k-5}..t_{k+5} (the first-derivative Savitzky-Golay filter,
//     with the actual output times), from those of them that have a crest, when at least 8
//     do and at least one on each side of t_k. It is exact for a quadratic x_c(t) (constant
//     crest deceleration) sampled evenly, and its noise is sigma_x / sqrt(sum (t_j - t_k)^2)
//     = sigma_x / (sqrt(110) dt). On the flat bed the refined crest wanders by sigma_x ~ 0.5
//     mm, but on the slope, as the front steepens and the cap becomes lopsided, by ~5.5 mm
//     (2.2 dp) at dp 2.5 mm, and 8-12 % of the outputs there have no crest at all (residuals
//     of a cubic fit over 1.9-2.3 s in the founding flume, scales 1 and 20, 2026-12-18). At
//     TimeOut 0.01 s that is 0.052 m/s, 6.5 % of c. The 5-output window used before (noise
//     sigma_x / (sqrt(10) dt), 0.17 m/s or 21 % of c, and no celerity within 2 outputs of a
//     missing crest) let noise reach u_c early: the crossing fired at X_b = 2.082 m at
//     scale 1 and 2.000 m (X_b'/20) at scale 20, 3.9 % apart; with 11 outputs 2.1215 and
//     2.1151 m, 0.30 % apart. 9 and 13 outputs give X_b within 0.2 % of those; 7 fire as
//     early as 5, and 17 fire late at scale 1 (2.228 m, in the swash). The window (0.1 s)
//     is still short against the time over which c changes on the slope (the crest crosses
//     the 0.5 m of the 1:10 beach in ~0.7 s).
//  5. Kinematic breaking criterion (kinematic_crossing): incipient breaking is the first
//     time the horizontal particle velocity at the crest reaches the crest's celerity,
//     u_c >= c (Wei, Kirby, Grilli & Subramanya 1995, J. Fluid Mech. 294; Grilli, Svendsen
//     & Subramanya 1997, J. Waterw. Port Coastal Ocean Eng. 123(3); Perlin, Choi & Tian
//     2013, Annu. Rev. Fluid Mech. 45). t_b and X_b are interpolated linearly in
//     u_c - c between the two outputs that bracket its sign change; H_b (crest elevation
//     above the still-water level), u_c and c likewise.
//  6. Cross-check (find_overhang): the first output where the front face has passed the
//     vertical, an overhang: a column ahead of the crest whose fluid top lies above a dry
//     gap, i.e. two vertically consecutive (non-isolated) fluid particles of the column
//     more than 3 dp apart (at least 2 dp of air between their surfaces; inside SPH fluid
//     particles stay about dp apart), with fluid below the gap, and no fluid particle at
//     all within 1.5 dp of the gap's middle (a column made sparse by the particles'
//     disorder has its gap filled by its neighbours' particles; an air pocket has not),
//     looked for up to 2 h0 ahead of the crest. The binned profile alone
//     cannot show a vertical face (its steepest slope is limited by the column width), and
//     an overhang is what a vertical front becomes one output later, so this time is an
//     upper bound of the time the front is vertical, and expected shortly after t_b.
// h_b: still-water level minus the bed at X_b (the highest fixed boundary particle within
// dp of X_b, plus dp/2: the real wall surface).
#pragma once

#include "surge/post/parts.hpp"

#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace surge::post {

// Column tops of the fluid over [x0, x0 + n dx) (NaN: no fluid in the column).
struct Profile {
    double x0 = 0, dx = 0;
    std::vector<double> top;           // highest fluid particle + dp/2, m
    std::vector<long> top_particle;    // index in the part of that particle, -1 when empty
    double x(std::size_t i) const { return x0 + (static_cast<double>(i) + 0.5) * dx; }
};

// Fluid particles of the part binned in columns of width dp over [x0, x1], sorted by z.
struct Columns {
    double x0 = 0, dx = 0;
    std::vector<std::vector<std::size_t>> particles;   // indices in the part, z ascending
    std::vector<std::vector<bool>> isolated;           // no other fluid particle within 1.5 dp
};

Columns fluid_columns(const Part& p, double dp, double x0, double x1);
Profile surface_profile(const Part& p, const Columns& c, double dp);

struct Crest {
    double x = 0;        // refined position, m
    double top = 0;      // elevation of the highest column top, m
    std::size_t column = 0;
    std::size_t particle = 0;   // the crest column's top particle
};

// The crest in [x_min, x_max] (see the header comment), empty when there is none.
std::optional<Crest> find_crest(const Profile& p, double x_min, double x_max, double swl,
                                double min_height);

// Largest vx of the fluid particles within `radius` of the crest's top particle.
double crest_velocity(const Part& p, const Columns& cols, const Crest& c, double radius);

// Median column top over [x_min, x_max]: the still-water level of the first part.
double still_water_level(const Profile& p, double x_min, double x_max);

// Highest fixed-boundary particle within dp of x, plus dp/2; NaN when there is none.
double bed_elevation(const Part& p, double x, double dp);

// Least-squares slope of x over the samples present among t_{k-m}..t_{k+m}, where at least
// min_points of them are (and one on each side of t_k); empty elsewhere. The default asks
// for all 2m+1.
std::vector<std::optional<double>> crest_celerity(const std::vector<double>& t,
                                                  const std::vector<std::optional<double>>& x,
                                                  int half_window = 2, int min_points = 1 << 30);

// First k with u_k >= c_k (both present, c_k > 0: a crest that stands or moves back has
// jumped to another feature, not slowed down), interpolated linearly from k-1 when k-1 has both
// with u < c: fraction f in [0, 1] of the way from output k-1 to k (f = 1: no bracket).
struct Crossing {
    std::size_t k = 0;
    double f = 1;
};
std::optional<Crossing> kinematic_crossing(const std::vector<std::optional<double>>& u,
                                           const std::vector<std::optional<double>>& c);

// x of the first column in (crest_x, x_max] whose fluid top lies above a dry gap of more
// than `gap` between consecutive non-isolated particle centres; empty when none.
std::optional<double> find_overhang(const Part& p, const Columns& c, double crest_x,
                                    double x_max, double gap);

// One part's measurements, and the whole analysis.
struct CrestSample {
    double t = 0;
    std::optional<double> x, top, u;   // empty: no crest in the region at this output
    std::optional<double> overhang_x;
};

// The start of the column that holds x, columns having an edge at `anchor`.
double column_origin(double anchor, double x, double dp);

// Steps 1-3 and the overhang of step 6 on one part: the crest in the search window
// [x_min, x_max] with the still-water level swl, columns with an edge at `anchor`, the
// overhang looked for up to `ahead` in front of the crest (no crest: all empty).
CrestSample measure_crest(const Part& p, double dp, double anchor, double x_min, double x_max,
                          double swl, double ahead);

struct BreakingRequest {
    std::optional<double> x_min, x_max;
};

struct BreakingResult {
    std::string criterion = "kinematic: crest particle velocity u_c reaches crest celerity c";
    double swl = 0;               // still-water level, m
    double x_min = 0, x_max = 0;  // wave region used (x_min: of the last part)
    double xb = 0, tb = 0, breaker_height = 0, breaker_depth = 0, bed_at_xb = 0;
    double crest_celerity = 0, crest_velocity = 0;
    std::optional<double> front_vertical_x, front_vertical_t;
    std::vector<CrestSample> samples;
    std::vector<std::optional<double>> celerity;
};

// The analysis of a series of crest samples (steps 4-6): fills xb, tb, breaker_height,
// crest_celerity, crest_velocity and front_vertical_*; throws RunError when u_c never
// reaches c (naming the last time looked at and the largest u_c/c).
void locate_breaking(BreakingResult& r, const std::string& where);

BreakingResult find_breaking(const RunFolder& run, const BreakingRequest& req);

void write_breaking_json(std::ostream& os, const BreakingResult& r);
std::string breaking_summary(const BreakingResult& r);

}  // namespace surge::post
