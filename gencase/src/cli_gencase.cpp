// `surge gencase CASE.xml OUTDIR [--dp X] [--quiet]`
#include "surge/gencase/cli.hpp"

#include "surge/core/cli_numbers.hpp"
#include "surge/gencase/gencase.hpp"

#include <memory>

namespace surge::gencase {
void add_command(CLI::App& app) {
    auto* cmd = app.add_subcommand("gencase", "Turn a DualSPHysics case XML into a case folder");
    struct Args {
        std::string xml, outdir;
        Options opt;
    };
    auto args = std::make_shared<Args>();
    cmd->add_option("CASE", args->xml, "DualSPHysics GenCase XML (e.g. examples/flume2d.xml)")->required();
    cmd->add_option("OUTDIR", args->outdir, "case folder to create (replaced if it exists)")->required();
    cmd->add_option("--dp", args->opt.dp_override, "particle spacing, overriding definition@dp")
        ->check(cli::kPositive);
    cmd->add_flag("--quiet", args->opt.quiet, "print nothing but warnings and errors");
    cmd->callback([args] { run_gencase(args->xml, args->outdir, args->opt); });
}
}  // namespace surge::gencase
