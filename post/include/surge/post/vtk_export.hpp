// `surge post vtk CASEDIR`: VTK files for ParaView from the HDF5 part files, for runs made
// with --no-vtk or for a subset of particles or fields (DualSPHysics PartVTK's job):
//   OUTDIR/part_NNNN.vtu + parts.pvd     the selected particles and fields
//   OUTDIR/bodies_NNNN.vtp + bodies.pvd  the floating bodies' surfaces at each output
#pragma once

#include "surge/post/parts.hpp"

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace surge::post {

// Which particles to write. A particle is kept when it passes every filter given.
struct ParticleFilter {
    std::string only_type;                   // "", "fluid", "bound" (fixed and moving), "floating"
    std::vector<int> only_mk;                // absolute mk values; empty: any
    std::optional<std::array<double, 6>> box;   // xmin, ymin, zmin, xmax, ymax, zmax (inclusive)
    bool keep(const Part& p, std::size_t i) const;
};

// Field names as users type them (DualSPHysics' VTK names in brackets):
// vel (Vel), press (Press), rho (Rhop), vorticity (Vor), type (Type), mk (Mk), id (Idp).
const std::vector<std::string>& vtk_field_names();

struct VtkExportOptions {
    std::vector<std::string> vars;           // empty: all but vorticity
    ParticleFilter filter;
    std::filesystem::path outdir;            // empty: CASEDIR/post/vtk
    bool bodies = true;                      // write the bodies' surfaces when there are any
};

struct VtkExportResult {
    std::filesystem::path outdir;
    std::vector<std::size_t> counts;         // particles written per part
    bool bodies_written = false;
};

// InputError for an unknown field, type or an empty box; RunError for I/O.
VtkExportResult export_vtk(const RunFolder& run, const VtkExportOptions& options);

// Checks the names of vars (InputError naming the unknown one and listing the valid).
void check_vtk_fields(const std::vector<std::string>& vars);

}  // namespace surge::post
