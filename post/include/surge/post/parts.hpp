// Reading a run's output: the case folder's constants and the part files in time order.
#pragma once

#include "surge/core/case_model.hpp"
#include "surge/solver/simulation.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace surge::post {

// One part file (out/part_NNNN.h5), as written by `surge run` (docs/file_formats.md):
// the solver's output frame plus where it came from.
struct Part : solver::Snapshot {
    std::filesystem::path file;
    int index = 0;
    int dim = 3;
};

// A case folder with its run output. Throws RunError (one line, naming the path) when
// the folder, its case.h5 or its out/ part files are missing or unreadable.
class RunFolder {
public:
    explicit RunFolder(const std::filesystem::path& casedir);
    const std::filesystem::path& dir() const { return dir_; }
    const CaseModel& config() const { return config_; }        // no particles loaded
    const std::vector<std::filesystem::path>& part_files() const { return parts_; }
    Part read(std::size_t k) const;

private:
    std::filesystem::path dir_;
    CaseModel config_;
    std::vector<std::filesystem::path> parts_;
};

Part read_part_file(const std::filesystem::path& file);

// Fluid-only copy (positions and densities) of a part, in the part's order.
struct FluidOnly {
    std::vector<double> pos;
    std::vector<float> rho, vel, press;
};
FluidOnly fluid_of(const Part& p);

}  // namespace surge::post
