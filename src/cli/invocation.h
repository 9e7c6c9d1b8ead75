// SPDX-License-Identifier: MIT
// How a result was made: the exact command line, every --set override and the working
// directory. Recorded in metrics.json ("invocation") and as the first lines of report.txt.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/commands.h"

namespace armbench {

// {"argv": [...], "sets": [...], "cwd": "..."}.
nlohmann::json InvocationJson(const RunArgs& a);

// "command: ...\ndirectory: ...\noverrides: ...\n\n", the command line quoted for a POSIX shell
// so that it can be pasted back.
std::string InvocationHeader(const RunArgs& a);

// `argv` joined with spaces, each word quoted for a POSIX shell where it needs it.
std::string ShellCommandLine(const std::vector<std::string>& argv);

}  // namespace armbench
