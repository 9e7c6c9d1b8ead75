// The subcommands behind the CLI. Each throws InputError / RunFailed; RunCli maps them to
// exit codes.
#pragma once

#include <CLI/CLI.hpp>
#include <limits>
#include <string>
#include <vector>

namespace armbench {

struct RunArgs {
  std::vector<std::string> scenarios;  // run: exactly one
  std::string out;
  std::vector<std::string> sets;
  bool quiet = false;
  int jobs = 1;
  bool sweep_series = false;
  std::string video;
  double fps =
      std::numeric_limits<double>::quiet_NaN();  // NaN (not given) = the scenario's video.fps
  std::string size;                              // "" = the scenario's video.size
  std::string camera;                            // "" = the scenario's video.camera
  std::vector<std::string> frame;                // {T, out.png}
  int seeds = 0;                                 // --seeds N: ensemble.seeds (0 = not given)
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

}  // namespace armbench
