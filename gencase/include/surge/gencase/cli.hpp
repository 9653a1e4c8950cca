#pragma once
#include <CLI/CLI.hpp>
namespace surge::gencase {
// Registers `surge gencase CASE.xml OUTDIR [--dp X] [--quiet]`.
void add_command(CLI::App& app);
void add_scale_command(CLI::App& app);  // `surge scale CASE.xml S -o OUT.xml` (scale.hpp)
}  // namespace surge::gencase
