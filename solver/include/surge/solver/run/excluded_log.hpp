// out/excluded.csv: one row per fluid particle that left the simulation, appended and
// flushed as they go, so the file is complete up to the last step even after a crash; a
// failed write (disk full) is cut back, so the file never ends in half a row.
#pragma once

#include "surge/core/staging.hpp"
#include "surge/solver/simulation.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace surge::solver {

class ExcludedLog {
public:
    // Fresh file with its header line (keep_bytes < 0), or an existing file cut back to
    // keep_bytes (a restart: rows written after the checkpoint are re-made by the rerun).
    ExcludedLog(const std::filesystem::path& path, long long keep_bytes = -1);

    void append(const std::vector<ExcludedParticle>& rows);
    long long bytes() const { return file_.bytes(); }   // file length after the last append
    std::uint64_t rows() const { return rows_; }        // rows appended by this object
    void sync() { file_.sync(); }                       // durable (before a checkpoint)

    static const char* header();

private:
    AppendFile file_;
    std::uint64_t rows_ = 0;
};

}  // namespace surge::solver
