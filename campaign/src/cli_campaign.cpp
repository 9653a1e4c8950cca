// `surge campaign STUDY.xml [--engine local|slurm] [--jobs N] [--dry-run] [-o DIR] [--no-plot]`
// and the hidden per-case form `surge campaign STUDY.xml --case ID -o DIR --threads N`.
#include "surge/campaign/case_runner.hpp"
#include "surge/campaign/cli.hpp"
#include "surge/campaign/engine.hpp"
#include "surge/campaign/study.hpp"
#include "surge/core/cli_numbers.hpp"

#include <memory>

namespace surge::campaign {

void add_command(CLI::App& app) {
    struct Args {
        std::string study, outdir, engine = "local", case_id;
        int jobs = 0, threads = 1;
        bool dry_run = false, no_plot = false;
    };
    auto a = std::make_shared<Args>();
    auto* cmd = app.add_subcommand(
        "campaign",
        "Run a boulder study: per scale the breaking-point case, then every boulder at every "
        "position on the slope; collect DIR/results.csv and plot it (docs/campaign.md)");
    cmd->add_option("STUDY", a->study, "study file (XML, docs/campaign.md)")->required();
    cmd->add_option("--engine", a->engine, "local: a process pool here; slurm: job arrays through sbatch")
        ->check(CLI::IsMember({"local", "slurm"}));
    cmd->add_option("--jobs", a->jobs,
                    "local: cases at once, each with max(1, cores/N) threads (default 1); slurm: "
                    "array tasks running at once (default: no limit)")
        ->check(cli::number_in(1, 1e6));
    cmd->add_flag("--dry-run", a->dry_run, "print the cases and their commands (slurm: write the job scripts), run nothing");
    cmd->add_option("-o,--output", a->outdir, "campaign folder (default: ./campaign_NAME)");
    cmd->add_flag("--no-plot", a->no_plot, "do not run scripts/plot_displacement.py on results.csv");
    // The per-case form both engines run (one job of the campaign); not for users.
    cmd->add_option("--case", a->case_id, "run one case of the study (used by the engines)")->group("");
    cmd->add_option("--threads", a->threads, "threads of the case's run (with --case)")->group("")
        ->check(cli::number_in(1, 1e6));
    cmd->callback([a] {
        const Study s = read_study(a->study);
        CampaignOptions o;
        o.study_file = std::filesystem::absolute(a->study).lexically_normal();
        o.outdir = std::filesystem::absolute(a->outdir.empty() ? "campaign_" + s.name : a->outdir).lexically_normal();
        if (!a->case_id.empty()) {
            const int rc = run_case(s, o.outdir, find_case(plan_cases(s), a->case_id), a->threads);
            if (rc != 0) throw CLI::RuntimeError(rc);
            return;
        }
        o.engine = a->engine;
        o.jobs = a->jobs;
        o.dry_run = a->dry_run;
        o.plot = !a->no_plot;
        const int rc = run_campaign(s, o);
        if (rc != 0) throw CLI::RuntimeError(rc);
    });
}

}  // namespace surge::campaign
