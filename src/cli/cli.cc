// The armbench command line. Every failure ends here as one line on stderr and an exit code:
// 0 success, 1 internal error, 2 bad input (command line, scenario, model), 3 run failed.
#include "cli/cli.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "cli/commands.h"
#include "core/error.h"
#include "core/mujoco_hooks.h"

namespace armbench {

int RunCli(int argc, char** argv) {
  InstallMujocoHooks();
  CLI::App app{"armbench: joint-torque observer and position-controller benchmarks on MuJoCo"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "help for every subcommand");

  RunArgs run_args;
  CLI::App* run = app.add_subcommand("run", "run a scenario and write its results");
  AddRunOptions(run, run_args, /*compare=*/false);

  RunArgs cmp_args;
  CLI::App* compare = app.add_subcommand(
      "compare", "run several scenarios and render them side by side in one clip");
  AddRunOptions(compare, cmp_args, /*compare=*/true);

  std::string validate_file;
  std::vector<std::string> validate_sets;
  CLI::App* validate =
      app.add_subcommand("validate", "check a scenario and the model it names without running it");
  validate->add_option("scenario", validate_file, "scenario JSON file")->required();
  validate->add_option("--set", validate_sets, "override a field: PATH=JSON (repeatable)");

  PlotArgs plot_args;
  CLI::App* plot = AddPlotCommand(app, plot_args);

  bool list_schema = false;
  CLI::App* list = app.add_subcommand(
      "list", "list controllers, observers and reference kinds with their parameters");
  list->add_flag("--schema", list_schema, "list every scenario field instead");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "armbench: command line: %s (see armbench --help)\n", e.what());
    return kExitBadInput;
  }
  try {
    if (*run) return CommandRun(run_args);
    if (*compare) return CommandCompare(cmp_args);
    if (*validate) return CommandValidate(validate_file, validate_sets);
    if (*list) return CommandList(list_schema);
    if (*plot) return CommandPlot(plot_args);
  } catch (const InputError& e) {
    std::fprintf(stderr, "armbench: %s\n", e.what());
    return kExitBadInput;
  } catch (const RunFailed& e) {
    std::fprintf(stderr, "armbench: %s\n", e.what());
    return kExitRunFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "armbench: internal error: %s\n", e.what());
    return kExitInternal;
  }
  return kExitInternal;
}

}  // namespace armbench
