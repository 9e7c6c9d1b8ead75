// SPDX-License-Identifier: MIT
// The armbench command line. Every failure ends here as one line on stderr and an exit code:
// 0 success, 1 internal error, 2 bad input (command line, scenario, model), 3 run failed,
// 4 regression (armbench check: a figure outside its golden tolerance). A write error of any
// command (WriteFailed, stdout included) is exit 3, mapped here once.
#include "cli/cli.h"

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <optional>

#include "cli/cmd_calibrate.h"
#include "cli/cmd_init.h"
#include "cli/cmd_model.h"
#include "cli/commands.h"
#include "cli/help_text.h"
#include "cli/plugin_options.h"
#include "cli/shipped_scenarios.h"
#include "core/error.h"
#include "core/mujoco_hooks.h"
#include "core/suggest.h"
#include "studies/golden.h"

namespace armbench {
namespace {

std::vector<std::string> SubcommandNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  return names;
}

// "run, compare, ..., calibrate, robustness or help": every command, from the app itself (a
// command added later is listed without editing a hint).
std::string CommandNames(const CLI::App& app, const std::string& last_separator) {
  const std::vector<std::string> names = SubcommandNames(app);
  std::string out;
  for (size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " " + last_separator + " " : ", ") + names[i];
  return out;
}

std::vector<std::string> OptionNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* opt : app.get_options())
    for (const std::string& l : opt->get_lnames()) names.push_back("--" + l);
  return names;
}

CLI::App* FindSubcommand(CLI::App& app, const std::string& name) {
  for (CLI::App* sub : app.get_subcommands({}))
    if (sub->get_name() == name) return sub;
  return nullptr;
}

std::string SeeHelp(const std::string& command) {
  return command.empty() ? " (see 'armbench --help')" : " (see 'armbench " + command + " --help')";
}

std::string UnknownCommand(const CLI::App& app, const std::string& typed) {
  std::string hint = DidYouMean(typed, SubcommandNames(app));
  if (hint.empty()) hint = " expected one of: " + CommandNames(app, "or");
  return "unknown command '" + typed + "';" + hint + SeeHelp("");
}

// The usage error of a misspelled command or long option, with its nearest known spelling; an
// empty optional when every word is known (CLI11 then checks the rest).
std::optional<std::string> MisspelledWord(CLI::App& app, const std::vector<std::string>& args) {
  if (args.empty()) return std::nullopt;
  const std::string& first = args[0];
  if (first.rfind("-", 0) == 0) {  // an option before any command
    const std::string name = first.substr(0, first.find('='));
    const std::vector<std::string> known = OptionNames(app);
    if (name == "-h" || std::find(known.begin(), known.end(), name) != known.end())
      return std::nullopt;
    return "unknown option '" + name + "';" +
           (DidYouMean(name, known).empty()
                ? std::string(" options of a command go after it, e.g. 'armbench run FILE " + name +
                              "'")
                : DidYouMean(name, known)) +
           SeeHelp("");
  }
  CLI::App* sub = FindSubcommand(app, first);
  if (!sub) return UnknownCommand(app, first);
  size_t from = 1;
  if (!sub->get_subcommands({}).empty() && args.size() > 1 && args[1][0] != '-') {
    // A command of commands (model import|check): its subcommand's options count.
    CLI::App* inner = FindSubcommand(*sub, args[1]);
    if (!inner)
      return "unknown command '" + first + " " + args[1] + "';" +
             DidYouMean(args[1], SubcommandNames(*sub)) + SeeHelp(first);
    sub = inner;
    from = 2;
  }
  const std::vector<std::string> known = OptionNames(*sub);
  for (size_t i = from; i < args.size(); ++i) {
    if (args[i] == "--") break;
    if (args[i].rfind("--", 0) != 0) continue;
    const std::string name = args[i].substr(0, args[i].find('='));
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    return "unknown option '" + name + "' for '" + first + "';" + DidYouMean(name, known) +
           SeeHelp(first);
  }
  if (first == "help" && args.size() > 1 && !FindSubcommand(app, args[1]) && args[1][0] != '-')
    return UnknownCommand(app, args[1]);
  return std::nullopt;
}

int UsageError(const std::string& what) {
  std::fprintf(stderr, "armbench: command line: %s\n", what.c_str());
  return kExitBadInput;
}

// The report on stdout is an output like any file: a write error there (a full disk under
// '> report.txt', /dev/full) is exit 3, not a success with a truncated report.
int CheckStdout(int code) {
  errno = 0;
  if (std::fflush(stdout) == 0 && !std::ferror(stdout)) return code;
  std::fprintf(stderr, "armbench: standard output: cannot write: %s\n",
               errno != 0 ? std::strerror(errno) : "write error");
  return code == kExitOk || code == kExitRegression ? kExitRunFailed : code;
}

// Every command's options, bound by CLI11 to these fields (so they outlive the parse).
struct Commands {
  RunArgs run_args, cmp_args;
  std::string validate_file;
  std::vector<std::string> validate_sets, validate_plugins, list_plugins;
  PlotArgs plot_args;
  bool list_schema = false;
  CheckArgs check_args;
  CalibrateArgs calibrate_args;
  RobustnessArgs robustness_args;
  MergeArgs merge_args;
  ModelArgs model_args;
  InitArgs init_args;
  ExportArgs export_args;
  ScoreArgs score_args;
  std::string help_topic;
  CLI::App *run = nullptr, *compare = nullptr, *validate = nullptr, *plot = nullptr,
           *list = nullptr, *check = nullptr, *calibrate = nullptr, *robustness = nullptr,
           *merge = nullptr, *init = nullptr, *export_cmd = nullptr, *score = nullptr,
           *help = nullptr;
  ModelCommands model;
};

// run, compare, validate, plot, list: running scenarios and looking at what can run.
void AddRunCommands(CLI::App& app, Commands& c) {
  c.run = app.add_subcommand("run", "run a scenario and write its results");
  AddRunOptions(c.run, c.run_args, /*compare=*/false);
  c.run->footer(HelpFooter("run"));

  c.compare = app.add_subcommand(
      "compare", "render several scenarios side by side (needs --video or --frame)");
  AddRunOptions(c.compare, c.cmp_args, /*compare=*/true);
  c.compare->footer(HelpFooter("compare"));

  c.validate =
      app.add_subcommand("validate", "check a scenario and the model it names without running it");
  c.validate->add_option("scenario", c.validate_file, "scenario JSON file")->required();
  c.validate->add_option("--set", c.validate_sets, "override a field: PATH=JSON (repeatable)");
  AddPluginOption(c.validate, c.validate_plugins);
  c.validate->footer(HelpFooter("validate"));

  c.plot = AddPlotCommand(app, c.plot_args);

  c.list = app.add_subcommand(
      "list", "list controllers, observers and reference kinds with their parameters");
  c.list->add_flag("--schema", c.list_schema, "list every scenario field instead");
  AddPluginOption(c.list, c.list_plugins);
  c.list->footer(HelpFooter("list"));
}

// check, calibrate, robustness, merge: commands over results and the studies' scoring.
void AddResultCommands(CLI::App& app, Commands& c) {
  c.check = app.add_subcommand(
      "check", "compare a result with a golden file (exit 4 when a figure is outside tolerance)");
  AddCheckOptions(c.check, c.check_args);
  c.check->footer(HelpFooter("check"));

  c.calibrate_args.common.argv = c.run_args.argv;
  c.calibrate_args.common.cwd = c.run_args.cwd;
  c.calibrate = app.add_subcommand(
      "calibrate",
      "fit nuisance parameters (e.g. the angle noise, per joint) to the paper's Table 2");
  AddCalibrateOptions(c.calibrate, c.calibrate_args);
  c.robustness_args.common = c.calibrate_args.common;
  c.robustness = app.add_subcommand(
      "robustness",
      "which observer or controller verdicts survive every scoring choice the paper leaves open");
  AddRobustnessOptions(c.robustness, c.robustness_args);

  c.merge_args.argv = c.run_args.argv;
  c.merge_args.cwd = c.run_args.cwd;
  c.merge = app.add_subcommand(
      "merge", "combine shard directories (run --shard K/N) into the result one run writes");
  AddMergeOptions(c.merge, c.merge_args);
  c.merge->footer(HelpFooter("merge"));
}

// model, init, export, score, help: bringing a robot or an estimate computed elsewhere.
void AddOtherCommands(CLI::App& app, Commands& c) {
  c.model = AddModelCommands(app, c.model_args);
  c.init = AddInitCommand(app, c.init_args);
  c.export_cmd = app.add_subcommand(
      "export",
      "write a run's inputs (t, measured angles, torque, reference) for an observer "
      "computed elsewhere");
  AddExportOptions(c.export_cmd, c.export_args);
  c.export_cmd->footer(HelpFooter("export"));

  c.score_args.argv = c.run_args.argv;
  c.score_args.cwd = c.run_args.cwd;
  c.score = app.add_subcommand(
      "score", "score an estimate computed elsewhere against a run's ground truth, as a built-in");
  AddScoreOptions(c.score, c.score_args);
  c.score->footer(HelpFooter("score"));

  c.help = app.add_subcommand("help", "this help, or a command's: armbench help COMMAND");
  c.help->add_option("command", c.help_topic, CommandNames(app, "or"));
  c.help->footer(HelpFooter("help"));
}

// The help text of the command `help` names (the formatter directly: App::help() would
// describe the selected subcommand, "help").
int PrintHelp(CLI::App& app, const std::string& help_topic) {
  CLI::App* topic = help_topic.empty() ? &app : FindSubcommand(app, help_topic);
  const std::string name = help_topic.empty() ? "armbench" : "armbench " + help_topic;
  std::fputs(topic->get_formatter()->make_help(topic, name, CLI::AppFormatMode::Normal).c_str(),
             stdout);
  return kExitOk;
}

// Runs the parsed command; throws InputError, RunFailed, WriteFailed (Dispatch maps them).
int RunCommand(CLI::App& app, Commands& c) {
  for (auto* list : {&c.run_args.scenarios, &c.cmp_args.scenarios,
                     &c.calibrate_args.common.scenarios, &c.robustness_args.common.scenarios})
    for (std::string& file : *list) file = ShippedScenarioPath(file);
  c.validate_file = ShippedScenarioPath(c.validate_file);
  // Every --plugin is opened once here, before any scenario is read.
  c.run_args.catalog = CatalogWithPlugins(c.run_args.plugins);
  c.cmp_args.catalog = CatalogWithPlugins(c.cmp_args.plugins);
  c.calibrate_args.common.catalog = CatalogWithPlugins(c.calibrate_args.common.plugins);
  c.robustness_args.common.catalog = CatalogWithPlugins(c.robustness_args.common.plugins);
  if (*c.run) return CommandRun(c.run_args);
  if (*c.compare) return CommandCompare(c.cmp_args);
  if (*c.merge) return CommandMerge(c.merge_args);
  if (*c.export_cmd) return CommandExport(c.export_args);
  if (*c.score) return CommandScore(c.score_args);
  if (*c.validate)
    return CommandValidate(c.validate_file, c.validate_sets,
                           CatalogWithPlugins(c.validate_plugins));
  if (*c.list) return CommandList(c.list_schema, CatalogWithPlugins(c.list_plugins));
  if (*c.help) return PrintHelp(app, c.help_topic);
  if (*c.check) return CommandCheck(c.check_args);
  if (*c.calibrate) return CommandCalibrate(c.calibrate_args);
  if (*c.robustness) return CommandRobustness(c.robustness_args);
  if (*c.plot) return CommandPlot(c.plot_args);
  if (*c.model.import) return CommandModelImport(c.model_args);
  if (*c.model.check) return CommandModelCheck(c.model_args);
  if (*c.init) return CommandInit(c.init_args);
  return kExitInternal;
}

int Dispatch(int argc, char** argv) {
  InstallMujocoHooks();
  const std::vector<std::string> args(argv + 1, argv + argc);
  CLI::App app{"armbench: joint-torque observer and position-controller benchmarks on MuJoCo",
               "armbench"};
  app.require_subcommand(1);
  app.set_help_all_flag("--help-all", "help for every command");
  app.add_flag("--version", "print the armbench and MuJoCo versions and the build type");
  app.footer(HelpFooter(""));

  Commands c;
  c.run_args.argv.assign(argv, argv + argc);
  std::error_code ec;
  c.run_args.cwd = std::filesystem::current_path(ec).string();
  c.cmp_args = c.run_args;
  AddRunCommands(app, c);
  AddResultCommands(app, c);
  AddOtherCommands(app, c);
  TidyHelp(&app);

  if (args.size() == 1 && args[0] == "--version") {
    std::fputs(VersionText().c_str(), stdout);
    return kExitOk;
  }
  if (args.empty())
    return UsageError("a command is required: " + CommandNames(app, "or") + SeeHelp(""));
  if (auto typo = MisspelledWord(app, args)) return UsageError(*typo);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const bool known = args[0].rfind("-", 0) != 0 && FindSubcommand(app, args[0]);
    return UsageError(e.what() + SeeHelp(known ? args[0] : ""));
  }
  try {
    return RunCommand(app, c);
  } catch (const InputError& e) {
    std::fprintf(stderr, "armbench: %s\n", e.what());
    return kExitBadInput;
  } catch (const RunFailed& e) {
    std::fprintf(stderr, "armbench: %s\n", e.what());
    return kExitRunFailed;
  } catch (const WriteFailed& e) {  // any command's output: "<file>: cannot write: <reason>"
    std::fprintf(stderr, "armbench: %s\n", e.what());
    return kExitRunFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "armbench: internal error: %s\n", e.what());
    return kExitInternal;
  }
}

}  // namespace

int RunCli(int argc, char** argv) { return CheckStdout(Dispatch(argc, argv)); }

}  // namespace armbench
