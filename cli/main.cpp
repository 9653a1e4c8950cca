// surge: one executable, one subcommand per tool (GROMACS style).
//   surge gencase CASE.xml OUTDIR   pre-processing (gencase/)
//   surge run CASEDIR               the SPH solver (solver/)
//   surge post ...                  post-processing (post/)
#include "surge/campaign/cli.hpp"
#include "surge/core/errors.hpp"
#include "surge/gencase/cli.hpp"
#include "surge/post/cli.hpp"
#include "surge/solver/cli.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"Surge: open SPH for coastal engineering (GenCase-style pre-processing, "
                 "WCSPH solver, post tools)"};
    app.set_version_flag("--version", std::string("surge ") + SURGE_VERSION);
    app.require_subcommand(1);
    surge::gencase::add_command(app);
    surge::gencase::add_scale_command(app);
    surge::solver::add_command(app);
    surge::post::add_commands(app);
    surge::campaign::add_command(app);
    surge::campaign::add_place_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const std::exception& e) {
        std::cerr << "surge: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
