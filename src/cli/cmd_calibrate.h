// SPDX-License-Identifier: MIT
// `armbench calibrate SCENARIO` and `armbench robustness SCENARIO` (each the procedure of the
// scenario's study, studies/study_commands.h): options only.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cli/commands.h"

namespace armbench {

struct CalibrateArgs {
  RunArgs common;  // scenario, --out, --set, --jobs, --quiet, --force, argv, cwd
  std::vector<std::string> parameters{"sensors.position.noise_std"};
  std::string statistic = "rms";
  std::string target = "paper";
  std::vector<double> bracket{1e-6, 1e-2};
  int seeds = 8;
  int table_seeds = 32;
};
void AddCalibrateOptions(CLI::App* app, CalibrateArgs& args);
int CommandCalibrate(const CalibrateArgs& args);

struct RobustnessArgs {
  RunArgs common;
  int seeds = 0;  // 0: not given (the observer study's default, 32)
};
void AddRobustnessOptions(CLI::App* app, RobustnessArgs& args);
int CommandRobustness(const RobustnessArgs& args);

}  // namespace armbench
