// SPDX-License-Identifier: MIT
// `armbench model import IN.xml -o OUT.xml` (model/import/mjcf_import.h) and
// `armbench model check FILE.xml`: bring a robot model into the shape armbench drives, and see
// what armbench sees in it.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace armbench {

struct ModelArgs {
  std::string in, out;
  std::vector<std::string> torque_limits;  // NAME=N_m
  std::string check_file;
};

struct ModelCommands {
  CLI::App* model = nullptr;
  CLI::App* import = nullptr;
  CLI::App* check = nullptr;
};

ModelCommands AddModelCommands(CLI::App& app, ModelArgs& args);
int CommandModelImport(const ModelArgs& args);
int CommandModelCheck(const ModelArgs& args);

}  // namespace armbench
