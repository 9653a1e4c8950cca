// Fuzz targets: the readers of what users hand to Surge (a case XML; case.h5, part and
// checkpoint files). Each takes raw bytes, writes them to a scratch file and reads it the
// way the tools do. An InputError or RunError is the expected answer to bad input; a crash,
// a hang or any other exception (a std::out_of_range from std::stoi, ...) is a defect.
// Driven by libFuzzer (fuzz_libfuzzer.cpp, clang) or by surge_fuzz (fuzz_driver.cpp, a
// seeded mutation driver that any compiler builds, run briefly by the default suite).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace surge::fuzz {

struct Target {
    const char* name;
    // Runs one input; returns normally when it was accepted or refused with a Surge error.
    void (*run)(const std::uint8_t* data, std::size_t size);
    // Example inputs to mutate, written by seed() into dir and returned.
    std::vector<std::filesystem::path> (*seed)(const std::filesystem::path& dir);
};

const std::vector<Target>& targets();
const Target* find_target(const std::string& name);

// Where the targets write their scratch files (one per process).
void set_scratch_dir(const std::filesystem::path& dir);

// Memory the targets may take: gencase refuses a lattice larger than this (its budget
// check reads the address-space limit), so a mutated dp gives an error, not minutes.
void limit_memory(std::size_t bytes);

}  // namespace surge::fuzz
