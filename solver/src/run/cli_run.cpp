// `surge run CASEDIR [--threads N] [--tmax T] [--tout T] [--restart] [--no-vtk]`
#include "surge/solver/run/cli.hpp"

#include "surge/core/cli_numbers.hpp"
#include "surge/solver/run/run_loop.hpp"

#include <memory>

namespace surge::solver {

void add_command(CLI::App& app) {
    auto opt = std::make_shared<RunOptions>();
    auto casedir = std::make_shared<std::string>();
    auto tmax = std::make_shared<double>(-1);
    auto tout = std::make_shared<double>(-1);
    auto no_vtk = std::make_shared<bool>(false);
    auto* cmd = app.add_subcommand("run", "Run the SPH solver on a case folder (writes CASEDIR/out)");
    cmd->add_option("CASEDIR", *casedir, "case folder made by `surge gencase`")->required();
    cmd->add_option("--threads", opt->threads, "OpenMP threads (default: all cores; more than the cores are not used)")
        ->check(cli::number_in(0, 1e6));
    auto* tmax_opt = cmd->add_option("--tmax", *tmax, "simulated time to reach, s (default: TimeMax)")
                         ->check(cli::kNonNegative);
    auto* tout_opt = cmd->add_option("--tout", *tout, "output interval, s (default: TimeOut)")
                         ->check(cli::kPositive);
    cmd->add_flag("--restart", opt->restart, "continue from CASEDIR/out/checkpoint.h5");
    cmd->add_flag("--no-vtk", *no_vtk, "write part_NNNN.h5 only (no .vtu, no parts.pvd)");
    cmd->callback([=] {
        RunOptions o = *opt;
        o.casedir = *casedir;
        if (tmax_opt->count()) o.tmax = *tmax;
        if (tout_opt->count()) o.tout = *tout;
        o.vtk = !*no_vtk;
        const RunOutcome r = run_case(o);   // RunError before the first step: main prints it
        // CLI11 passes a RuntimeError's exit code through without printing anything; the
        // run loop has already said what happened (console and run.log).
        if (r.exit_code != 0) throw CLI::RuntimeError(r.exit_code);
    });
}

}  // namespace surge::solver
