// `surge campaign STUDY.xml [--engine local|slurm] [--jobs N] [--dry-run] [-o DIR] [--no-plot]`
// and the hidden per-case form `surge campaign STUDY.xml --case ID -o DIR --threads N`.
#include "surge/campaign/case_runner.hpp"
#include "surge/campaign/cli.hpp"
#include "surge/campaign/engine.hpp"
#include "surge/campaign/place.hpp"
#include "surge/campaign/study.hpp"
#include "surge/core/cli_numbers.hpp"
#include "surge/core/errors.hpp"

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

namespace surge::campaign {

void add_command(CLI::App& app) {
    struct Args {
        std::string study, outdir, engine = "local", case_id, part, sbatch;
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
    cmd->add_option("--sbatch", a->sbatch,
                    "slurm: more sbatch arguments for every job, whitespace-separated, e.g. "
                    "\"--time=12:00:00 --partition=compute --account=coast --mem-per-cpu=4G\"");
    cmd->add_flag("--no-plot", a->no_plot,
                  "do not run scripts/plot_displacement.py and scripts/study_report.py (the plot and the results page)");
    // The per-case form both engines run (one job of the campaign); not for users.
    cmd->add_option("--case", a->case_id, "run one case of the study (used by the engines)")->group("");
    cmd->add_option("--threads", a->threads, "threads of the case's run (with --case)")->group("")
        ->check(cli::number_in(1, 1e6));
    cmd->add_option("--part", a->part, "the part of the study the case belongs to (with --case)")->group("");
    cmd->callback([a] {
        const Study s = read_study(a->study);
        CampaignOptions o;
        o.study_file = std::filesystem::absolute(a->study).lexically_normal();
        o.outdir = std::filesystem::absolute(a->outdir.empty() ? "campaign_" + s.name : a->outdir).lexically_normal();
        if (!a->case_id.empty()) {
            const Study& part = study_part(s, a->part);
            const int rc = run_case(part, o.outdir, find_case(plan_cases(part), a->case_id), a->threads);
            if (rc != 0) throw CLI::RuntimeError(rc);
            return;
        }
        o.engine = a->engine;
        o.jobs = a->jobs;
        o.dry_run = a->dry_run;
        o.plot = !a->no_plot;
        std::istringstream words(a->sbatch);
        for (std::string w; words >> w;) {
            if (w.rfind("--", 0) != 0)
                throw InputError("--sbatch", 0, "", "'" + w + "': expected sbatch options of the form --name=value");
            o.sbatch.push_back(w);
        }
        if (!o.sbatch.empty() && o.engine != "slurm")
            throw InputError("--sbatch", 0, "", "only with --engine slurm");
        const int rc = run_campaign(s, o);
        if (rc != 0) throw CLI::RuntimeError(rc);
    });
}

void add_place_command(CLI::App& app) {
    struct Args {
        std::string in, out, slope;
        PlaceRequest req;
        double x = 0, along = 0, y = 0;
    };
    auto a = std::make_shared<Args>();
    auto* cmd = app.add_subcommand(
        "place",
        "Move a box-shaped floating body of a case XML onto a slope: its bottom-face centre at "
        "x = X or a distance S along the slope from its toe, turned with the slope and lifted "
        "dp/2 along its normal (as surge campaign places boulders; docs/gencase.md)");
    cmd->add_option("CASE", a->in, "DualSPHysics case XML with the body")->required();
    cmd->add_option("--mkbound", a->req.mkbound, "the body's mkbound (casedef/floatings)")->required();
    cmd->add_option("--slope", a->slope,
                    "TOEX,TOEZ,GRADIENT: the slope's surface z = TOEZ + GRADIENT (x - TOEX), in m "
                    "(the real surface, dp/2 beyond its particles; founding flume: 1.65,0,0.1)")
        ->required();
    auto* ox = cmd->add_option("--x", a->x, "x of the bottom-face centre, m");
    auto* os = cmd->add_option("--along", a->along, "distance of the bottom-face centre from the toe, measured along the slope, m");
    ox->excludes(os);
    auto* oy = cmd->add_option("--y", a->y, "3-D: y of the body's centre, m");
    cmd->add_option("-o,--output", a->out, "the case XML to write (its folder must exist)")->required();
    cmd->callback([a, ox, os, oy] {
        double v[3];
        char tail = 0;
        if (std::sscanf(a->slope.c_str(), "%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &tail) != 3)
            throw InputError("--slope", 0, "", "'" + a->slope + "': expected TOEX,TOEZ,GRADIENT (three numbers)");
        PlaceRequest r = a->req;
        r.toex = v[0];
        r.toez = v[1];
        r.gradient = v[2];
        if (ox->count()) r.x = a->x;
        if (os->count()) r.along = a->along;
        if (oy->count()) r.y = a->y;
        const PlaceResult p = place_body_file(a->in, a->out, r);
        std::printf("surge place: mkbound %d (box %.6g x %.6g m) at x = %.6g m, %.6g m along the slope "
                    "from its toe: move (%.9g, %.9g, %.9g), rotate %.9g deg about y; written to %s\n",
                    r.mkbound, p.length, p.height, p.x, p.along, p.pose.move[0], p.pose.move[1],
                    p.pose.move[2], p.pose.angle_deg, a->out.c_str());
    });
}

}  // namespace surge::campaign
