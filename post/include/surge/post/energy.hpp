// `surge post energy CASEDIR`: the energy budget of a run, per part file, so users can see
// the numerical dissipation of their SPH settings (a known weakness of SPH wave
// propagation: artificial viscosity and density diffusion take energy out).
//
//   fluid kinetic    sum_a m_a |v_a|^2 / 2
//   fluid potential  sum_a -m_a g.r_a                 (datum: z = 0, i.e. m g z)
//   fluid elastic    sum_a m_a e(rho_a), e the Tait equation of state's internal energy per
//                    unit mass, e(rho) = int_rho0^rho p(r)/r^2 dr (compressible potential
//                    energy; Monaghan 1992, Sec. 2.6, for the weakly compressible fluid)
//   body kinetic     M |v_c|^2 / 2 + w.(R I0 R^T) w / 2 per floating body (out/floating.csv)
//   body potential   -M g.c per floating body
// Boundary particles carry none (fixed or moved by a prescribed motion, whose work is not
// counted: a wavemaker feeds energy in). In 2-D the values are per metre of width (J/m),
// as the particle masses are.
#pragma once

#include "surge/post/parts.hpp"

#include <iosfwd>
#include <vector>

namespace surge::post {

// e(rho) for p = B [(rho/rho0)^gamma - 1]:
//   e = B/(rho0 (gamma - 1)) [(rho/rho0)^(gamma-1) - 1] + B (1/rho - 1/rho0)   (>= 0).
double tait_internal_energy(double rho, double rho0, double b, double gamma);

struct EnergyRow {
    double time = 0;
    double fluid_kinetic = 0, fluid_potential = 0, fluid_elastic = 0;
    double body_kinetic = 0, body_potential = 0;
    double total() const {
        return fluid_kinetic + fluid_potential + fluid_elastic + body_kinetic + body_potential;
    }
};

// RunError when floating bodies exist but out/floating.csv lacks a row at a part's time.
std::vector<EnergyRow> energy_series(const RunFolder& run);
void write_energy_csv(std::ostream& os, const std::vector<EnergyRow>& rows, int dim);

}  // namespace surge::post
