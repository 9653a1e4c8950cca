#pragma once
#include <CLI/CLI.hpp>
namespace surge::solver {
// Registers `surge run CASEDIR [--threads N] [--tmax T] [--tout T] [--restart] [--no-vtk]`.
void add_command(CLI::App& app);
}  // namespace surge::solver
