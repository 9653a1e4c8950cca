// casedef/initials: initial conditions GenCase applies to the generated particles, read
// into a list of operations and applied in file order once the particles exist.
//   <velocity mkfluid="0" x y z/>               a uniform velocity vector
//   <velocity mkfluid><direction/><velocity v/> a magnitude along a direction; velocity2 is
//                                               linear in z through (z, v), (z2, v2) and
//                                               velocity3 the parabola through three points,
//                                               both extrapolated (DualSPHysics JDsInitialize)
//   <moverandom mkfluid|mkbound randomseed dpxyz|dpx,dpy,dpz/>  random displacements
//   <move mkfluid x y z/>                      every selected particle moved by (x, y, z)
//   <densityuniform mkfluid rhop/>              the density set to rhop
//   <densitygradient mkfluid><pos1 rhop/><pos2 rhop/>  the density linear along pos1 ->
//                                               pos2 (extrapolated beyond them)
//   <densitydepth mkfluid>[<posswl/>] [<gravity/>] [<rhop0/>] [<gamma/>] [<b/>]
//                                               hydrostatic (Tait) density below the still
//                                               water at posswl (absent: the highest
//                                               selected particle), the case's constants
//                                               where not given
// The three density ones apply after the hydrostatic initial densities (rhopgradient).
// Each may carry <onlypos><posmin/><posmax/></onlypos> and active="false".
#pragma once

#include "case_reader.hpp"

namespace surge::gencase {

// Reads <initials> into x.initials (InitialOp, case_reader.hpp).
void read_initials(CaseXml& x, const xml::Elem* e, std::vector<InitialOp>& ops);

// Reads execution/special/initialize (DualSPHysics' _FmtXML_Initialize): each
// <fluidvelocity> (the format of initials' <velocity>) becomes one more operation after
// casedef/initials' (DualSPHysics applies it as the run starts: the same particles at t = 0);
// each <boundnormal_*> gets a note, Surge computing the normals from the drawn solids.
void read_initialize(CaseXml& x, const xml::Elem* e, std::vector<InitialOp>& ops);

// Applies the operations to m.particles and adds one note each: those on positions and
// velocities (densities false), before the densities are set; the density ones (densities
// true), after.
void apply_initials(CaseXml& x, CaseModel& m, std::vector<InitialOp>& ops, bool densities);

}  // namespace surge::gencase
