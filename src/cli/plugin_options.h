// SPDX-License-Identifier: MIT
// `--plugin PATH` (repeatable): the catalog of a command, built once after the command line is
// parsed and handed to every scenario it loads. Without --plugin it is the registered studies
// with the built-in kinds.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "scenario/study_catalog.h"

namespace armbench {

void AddPluginOption(CLI::App* app, std::vector<std::string>& paths);

// The registered studies with the built-in kinds plus those of the libraries at `paths`.
// Throws InputError naming the --plugin that failed.
std::shared_ptr<const StudyCatalog> CatalogWithPlugins(const std::vector<std::string>& paths);

}  // namespace armbench
