// SPDX-License-Identifier: MIT
// The top-level files every result directory gets once its study has reported, whether it was
// run here (`armbench run`) or merged from shards (`armbench merge`): metrics.json with how it
// was made and the units, report.txt headed by the same, and copies of the models.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "runner/result_tree.h"
#include "studies/run_study.h"

namespace armbench {

// Adds "invocation" and "units" to result.metrics, then metrics.json, report.txt (`header`
// first, when there is a report) and the models (cli/portable_models.h) to `files`.
void AddResultFiles(StudyResult& result, const nlohmann::json& invocation,
                    const std::string& header, ResultTree& files);

}  // namespace armbench
