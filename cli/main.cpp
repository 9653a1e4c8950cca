// surge: one executable, one subcommand per tool (GROMACS style).
//   surge gencase CASE.xml OUTDIR   pre-processing (gencase/)
//   surge run CASEDIR               the SPH solver (solver/)
//   surge post ...                  post-processing (post/)
// Exit status: core/exit_codes.hpp (docs/running.md#exit-status).
#include "surge/campaign/cli.hpp"
#include "surge/core/errors.hpp"
#include "surge/core/exit_codes.hpp"
#include "surge/gencase/cli.hpp"
#include "surge/post/cli.hpp"
#include "surge/solver/run/cli.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

namespace {

// CLI11 answers `surge frobnicate` with "A subcommand is required": name the word instead.
// Levels with subcommands (surge, surge post) take no options with values, so the first
// word that is not an option is the subcommand.
std::string unknown_subcommand(CLI::App& app, int argc, char** argv) {
    CLI::App* level = &app;
    std::string path = "surge";
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--") break;
        if (a.empty() || a[0] == '-') continue;
        const auto subs = level->get_subcommands([](CLI::App*) { return true; });
        if (subs.empty()) return {};
        CLI::App* next = nullptr;
        std::string names;
        for (CLI::App* s : subs) {
            if (s->get_name() == a) next = s;
            names += (names.empty() ? "" : ", ") + s->get_name();
        }
        if (!next)
            return "unknown command '" + surge::shown(a, 40) + "' for `" + path +
                   "` (expected one of: " + names + "; see `" + path + " --help`)";
        level = next;
        path += " " + a;
    }
    return {};
}

}  // namespace

int main(int argc, char** argv) {
    namespace ec = surge::exit_code;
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
    if (const std::string bad = unknown_subcommand(app, argc, argv); !bad.empty()) {
        std::cerr << "surge: error: " << bad << "\n";
        return ec::kUsage;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::RuntimeError& e) {
        return e.get_exit_code();   // a tool's own status (surge run), already reported
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);   // --help, --version
        // One line like every other error (CLI11 adds a second, "Run with --help ...").
        std::cerr << "surge: error: " << surge::shown(e.what(), 2000) << " (see --help)\n";
        return ec::kUsage;
    } catch (const std::exception& e) {
        // One line, whatever the error quotes (a message is never a dump of the input).
        std::cerr << "surge: error: " << surge::shown(e.what(), 2000) << "\n";
        return ec::of(e);
    }
    return ec::kOk;
}
