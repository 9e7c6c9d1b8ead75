// SPDX-License-Identifier: MIT
// The subcommands behind the CLI. Each throws InputError / RunFailed; RunCli maps them to
// exit codes.
#pragma once

#include <CLI/CLI.hpp>
#include <limits>
#include <string>
#include <vector>

#include "figures/figures.h"
#include "scenario/scenario.h"

namespace armbench {

// Figure options shared by `plot` and `run/compare --plots`.
struct FigureArgs {
  int bins = 0;  // 0 = Freedman-Diaconis
  bool log_density = false;
  std::vector<double> zoom;  // {T0, T1} or empty
  int width = 1200;
};

struct PlotArgs {
  std::vector<std::string> dirs;
  FigureArgs figures;
  std::vector<std::string> clips;
  std::string index;
  bool quiet = false;
};

struct RunArgs {
  std::vector<std::string> scenarios;  // run: exactly one
  std::string out;
  std::vector<std::string> sets;
  bool quiet = false;
  bool report_to_stdout = true;  // false: report.txt only (the Python module returns it)
  int jobs = 1;
  bool sweep_series = false;
  bool no_series = false;  // --no-series: metrics only (runner/batch.h BatchOptions::series)
  bool force = false;  // --force: replace an existing --out that is not an armbench result
  std::string video;
  std::string fps;                 // "" = the scenario's video.fps
  std::string size;                // "" = the scenario's video.size
  std::string camera;              // "" = the scenario's video.camera
  std::vector<std::string> frame;  // {T, out.png}
  std::string strip;               // --strip error|torque: plot strip under each tile
  // How the result was made, recorded in metrics.json and report.txt (cli/invocation.h).
  std::vector<std::string> argv;  // the whole command line as the process got it
  std::string cwd;                // the working directory it ran in
  int seeds = 0;                  // --seeds N: ensemble.seeds (0 = not given)
  bool plots = false;             // figures + report.html after the run
  FigureArgs figures;
  double from = std::numeric_limits<double>::quiet_NaN();  // clip trim [s]; NaN = whole run
  double to = std::numeric_limits<double>::quiet_NaN();
  std::string shard;    // --shard K/N: run one slice of the members (cli/cmd_run_shard.cc)
  bool resume = false;  // --resume: keep the members a shard directory already holds
  std::vector<std::string> plugins;  // --plugin PATH (cli/plugin_options.h)
  // Studies and kinds every scenario of the command is loaded against; set after parsing
  // (CatalogWithPlugins(plugins)).
  std::shared_ptr<const StudyCatalog> catalog;
};

struct MergeArgs {
  std::string out;
  std::vector<std::string> dirs;
  bool force = false;
  bool quiet = false;
  std::vector<std::string> argv;  // as RunArgs: recorded in the merged metrics.json
  std::string cwd;
};

struct ExportArgs {
  std::string result_dir, out;
  bool force = false, quiet = false;
};

struct ScoreArgs {
  std::string result_dir, estimates, out;
  std::string name = "external";
  bool force = false, quiet = false;
  std::vector<std::string> argv;  // as RunArgs: recorded in metrics.json and report.txt
  std::string cwd;
};

struct CheckArgs {
  std::string result_dir, against, write, about;
};

void AddRunOptions(CLI::App* app, RunArgs& args, bool compare);
int CommandRun(const RunArgs& args);
int CommandCompare(const RunArgs& args);
// --shard: runs shard K/N of `s` into its shard directory (runner/shard.h).
int RunShard(const RunArgs& args, Scenario s);
void AddMergeOptions(CLI::App* app, MergeArgs& args);
int CommandMerge(const MergeArgs& args);
int CommandValidate(const std::string& file, const std::vector<std::string>& sets,
                    const std::shared_ptr<const StudyCatalog>& catalog);
int CommandList(bool schema, const std::shared_ptr<const StudyCatalog>& catalog);
void AddCheckOptions(CLI::App* app, CheckArgs& args);
int CommandCheck(const CheckArgs& args);
void AddExportOptions(CLI::App* app, ExportArgs& args);
int CommandExport(const ExportArgs& args);
void AddScoreOptions(CLI::App* app, ScoreArgs& args);
int CommandScore(const ScoreArgs& args);
CLI::App* AddPlotCommand(CLI::App& app, PlotArgs& args);
void AddFigureOptions(CLI::App* app, FigureArgs& args);
int CommandPlot(const PlotArgs& args);
figures::FigureOptions ToFigureOptions(const FigureArgs& args);  // throws InputError

}  // namespace armbench
