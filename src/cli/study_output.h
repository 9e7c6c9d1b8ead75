// SPDX-License-Identifier: MIT
// The result directory of a study command (calibrate, robustness): --out or
// results/<kind>/<scenario name>/, a JSON document and report.txt, written atomically (nothing
// on bad input: the directory appears at Commit).
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/commands.h"
#include "runner/output_dir.h"
#include "scenario/scenario.h"

namespace armbench {

// The options every study command shares: --set, --out (default results/<kind>/<scenario
// name>), --jobs (what runs in parallel: `jobs_help`), --quiet, --force.
void AddStudyOptions(CLI::App* app, RunArgs& common, const std::string& kind,
                     const std::string& jobs_help);

// Opens --out (default results/<kind>/<scenario name>). Throws InputError.
std::unique_ptr<OutputDir> OpenStudyOutput(const RunArgs& common, const Scenario& s,
                                           const std::string& kind);

// Adds the invocation to `doc`, writes `doc_name` and report.txt, commits, prints `text` on
// stdout (and where the results are on stderr unless --quiet). Returns kExitOk.
int FinishStudyOutput(OutputDir& out, const RunArgs& common, const std::string& doc_name,
                      nlohmann::json& doc, const std::string& text);

}  // namespace armbench
