// The subcommands behind the CLI. Each throws InputError / RunFailed; RunCli maps them to
// exit codes.
#pragma once

#include <CLI/CLI.hpp>
#include <limits>
#include <string>
#include <vector>

#include "figures/figures.h"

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
};

struct CheckArgs {
  std::string result_dir, against, write, about;
};

void AddRunOptions(CLI::App* app, RunArgs& args, bool compare);
int CommandRun(const RunArgs& args);
int CommandCompare(const RunArgs& args);
int CommandValidate(const std::string& file, const std::vector<std::string>& sets);
int CommandList(bool schema);
void AddCheckOptions(CLI::App* app, CheckArgs& args);
int CommandCheck(const CheckArgs& args);
CLI::App* AddPlotCommand(CLI::App& app, PlotArgs& args);
void AddFigureOptions(CLI::App* app, FigureArgs& args);
int CommandPlot(const PlotArgs& args);
figures::FigureOptions ToFigureOptions(const FigureArgs& args);  // throws InputError

}  // namespace armbench
