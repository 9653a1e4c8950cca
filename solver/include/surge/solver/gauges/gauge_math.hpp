// Free-surface elevation and point probes from particles, as DualSPHysics MeasureTool
// computes them (docs/design.md §3, Gauges). Shared by the in-run gauges and `surge post
// gauges`, so both give the same number for the same particles.
//
// Elevation at (x, y): sample the vertical segment [z0, z1] every dz; at each sample the
// fluid kernel sum S(z) = sum_b (m_b / rho_b) W(|r - r_b|) (a partition of unity, 1 inside
// the fluid, 1/2 on a flat surface in 3-D); the surface is the highest z where S reaches
// the threshold (0.5 in 3-D, 0.4 in 2-D, MeasureTool's values), located between the
// samples by linear interpolation of S. No sample reaching it: no water (empty).
#pragma once

#include "surge/core/case_model.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace surge::solver {

// Fluid particles the gauge looks at (positions x, y, z per particle).
struct FluidCloud {
    const double* pos = nullptr;
    const float* rho = nullptr;
    std::size_t count = 0;
    double mass = 0;  // fluid particle mass (same for all, rho0 dp^D)
};

struct GaugeKernel {
    int kernel = 2;  // DualSPHysics Kernel: 1 cubic spline, 2 Wendland
    int dim = 3;
    double h = 0;
    double w(double r) const;      // kernel value
    double support() const { return 2 * h; }
};

// Empty when p lies inside the case domain (y is free in 2-D; z only checked when
// check_z), else "(x, y, z) lies outside the case domain [..] x [..] x [..]", for the
// error messages of in-run and post gauges.
std::string outside_domain(const CaseModel& m, const Vec3& p, bool check_z = true);

// Whether the segment a-b meets the case domain anywhere (y free in 2-D). A gauge that
// does not is still run, as DualSPHysics runs it: it sees no water.
bool segment_meets_domain(const CaseModel& m, const Vec3& a, const Vec3& b);

// MeasureTool's threshold of the kernel sum at the free surface.
inline double surface_threshold(int dim) { return dim == 2 ? 0.4 : 0.5; }

// Indices of the particles within the kernel support of the vertical line at (x, y)
// (in 2-D y is ignored). Callers may pass any superset to the functions below.
std::vector<std::uint32_t> near_vertical_line(const FluidCloud& c, const GaugeKernel& k, double x,
                                              double y);

double kernel_sum(const FluidCloud& c, const std::vector<std::uint32_t>& near,
                  const GaugeKernel& k, double x, double y, double z);

// The most samples free_surface_elevation is asked to take on one segment (post gauges
// --dz, in-run pointdp): finer steps only cost time, the kernel sum being smooth over dp.
inline constexpr double kMaxColumnSamples = 1e6;

std::optional<double> free_surface_elevation(const FluidCloud& c,
                                             const std::vector<std::uint32_t>& near,
                                             const GaugeKernel& k, double x, double y, double z0,
                                             double z1, double dz);

// ---- swl gauges (execution/special/gauges/swl), DualSPHysics 5.4 semantics ----
// DualSPHysics' gauge format (_FmtXML_Gauges, "Calculates Surface Water Level in a line of
// points") samples the line point0 -> point2, in any direction, every pointdp; a sample has
// water when its kernel-weighted fluid mass exceeds masslimit (coef x the fluid particle
// mass, default 0.5 in 3-D and 0.4 in 2-D; or a mass in kg). That mass is the particle
// mass times the kernel sum S above, so the test is S > masslimit / massfluid.
//
// Number of equal steps the line is cut into: floor(length / pointdp), one more when the
// rest is at least pointdp / 10, at least one; 0 for a line of no length (one sample).
long swl_steps(double length, double pointdp);

// Indices of the particles within the kernel support of the segment a-b (in 2-D y is
// ignored): the superset swl_point needs.
std::vector<std::uint32_t> near_segment(const FluidCloud& c, const GaugeKernel& k, const Vec3& a,
                                        const Vec3& b);

// The water level on the line, as DualSPHysics measures it: walking from point0 towards
// point2, the first place where a sample with water is followed by one without (dry
// samples before the first water, below a bed or outside the domain, are passed over),
// placed between the two by linear interpolation of S. No sample with water: point0. Water
// up to the last sample: point2.
Vec3 swl_point(const FluidCloud& c, const std::vector<std::uint32_t>& near, const GaugeKernel& k,
               const Vec3& point0, const Vec3& point2, double pointdp, double threshold);

// ---- maxz gauges (execution/special/gauges/maxz) ----
// The highest fluid particle within `radius` of the vertical through `bottom` (horizontal
// distance: x and y in 3-D, x in 2-D) with bottom.z <= z <= top; bottom.z when there is none.
double max_fluid_z(const FluidCloud& c, int dim, const Vec3& bottom, double top, double radius);

// Shepard-normalised interpolation of a per-particle field (n_comp values each) at a point;
// empty when no fluid particle is within the support.
std::optional<std::vector<double>> shepard_interpolate(const FluidCloud& c, const float* field,
                                                       int n_comp, const GaugeKernel& k,
                                                       double x, double y, double z);

}  // namespace surge::solver
