// Output frames: out/part_NNNN.h5 (the data, for post tools and h5py), part_NNNN.vtu
// (for ParaView) and parts.pvd (the time series). Layout in docs/file_formats.md.
//
// Part files hold only deterministic content (no wall-clock times, no HDF5 object
// timestamps) so that a run and its restart write byte-identical files.
#pragma once

#include "surge/solver/simulation.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace surge::solver {

inline constexpr const char* kPartFormat = "surge-part";
inline constexpr int kPartFormatVersion = 1;

struct PartInfo {
    int index = 0;            // NNNN
    std::uint64_t step = 0;   // solver step at which it was taken
    int dim = 3;
    std::string case_name;
};

std::string part_stem(int index);   // "part_0007"

// Both written to a temporary name and renamed, so a part file is whole or absent.
void write_part_h5(const std::filesystem::path& path, const Snapshot& s, const PartInfo& info);
void write_part_vtu(const std::filesystem::path& path, const Snapshot& s);

// The ParaView collection, rewritten (atomically) after each output.
class PvdSeries {
public:
    explicit PvdSeries(std::filesystem::path path) : path_(std::move(path)) {}
    void add(double time, const std::string& file);   // and rewrite
    void set(std::vector<std::pair<double, std::string>> entries) { entries_ = std::move(entries); }
    void rewrite() const;
    const std::vector<std::pair<double, std::string>>& entries() const { return entries_; }

private:
    std::filesystem::path path_;
    std::vector<std::pair<double, std::string>> entries_;
};

}  // namespace surge::solver
