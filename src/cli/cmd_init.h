// SPDX-License-Identifier: MIT
// `armbench init --model FILE.xml [--study observer|controller] [-o OUT.json]`: a starting
// scenario for an arm, sized to it (studies/arm_sizing.h), as its study declares it (StudyInfo::init), that `armbench run` accepts as is.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace armbench {

struct InitArgs {
  std::string model, study, out;  // study: default the first with a starting scenario
  double speed_limit = 1.0;  // [rad/s], peak joint speed of the excitation trajectory
};

CLI::App* AddInitCommand(CLI::App& app, InitArgs& args);
int CommandInit(const InitArgs& args);

}  // namespace armbench
