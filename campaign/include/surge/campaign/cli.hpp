#pragma once
#include <CLI/CLI.hpp>
namespace surge::campaign {
// Registers `surge campaign STUDY.xml [--engine local|slurm] [--jobs N] [--dry-run] [-o DIR]`.
void add_command(CLI::App& app);
// Registers `surge place CASE.xml --mkbound N --slope TOEX,TOEZ,GRADIENT (--x X | --along S) -o OUT.xml`.
void add_place_command(CLI::App& app);
}  // namespace surge::campaign
