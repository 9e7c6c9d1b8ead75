// SPDX-License-Identifier: MIT
// What `armbench --help`, `armbench help [COMMAND]` and `armbench --version` print, beyond
// the option lists CLI11 makes: examples, exit codes, where outputs go, pointers to docs/.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace armbench {

// "armbench <semantic version> (<commit>)\nMuJoCo <version> (mj_version() = N)\nbuild type: ...\n".
std::string VersionText();

// The footer of the top-level help and of each subcommand's help ("run", "compare",
// "validate", "list", "help").
std::string HelpFooter(const std::string& command);

// Gives every option and positional of `app` a readable value name (DIR, PATH=JSON, N, ...)
// instead of CLI11's generated ones ("TEXT x 2", "INT:INT in [1 - 64]"), and sets the help
// layout. Options without an entry in the table keep CLI11's text.
void TidyHelp(CLI::App* app);

}  // namespace armbench
