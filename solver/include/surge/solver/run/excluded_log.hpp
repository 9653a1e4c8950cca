// out/excluded.csv: one row per fluid particle that left the simulation, appended and
// flushed as they go, so the file is complete up to the last step even after a crash.
#pragma once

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
    ~ExcludedLog();
    ExcludedLog(const ExcludedLog&) = delete;
    ExcludedLog& operator=(const ExcludedLog&) = delete;

    void append(const std::vector<ExcludedParticle>& rows);
    long long bytes() const { return bytes_; }   // file length after the last flush
    std::uint64_t rows() const { return rows_; } // rows appended by this object

    static const char* header();

private:
    std::filesystem::path path_;
    std::FILE* f_ = nullptr;
    long long bytes_ = 0;
    std::uint64_t rows_ = 0;
};

}  // namespace surge::solver
