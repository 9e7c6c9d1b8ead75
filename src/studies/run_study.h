// SPDX-License-Identifier: MIT
// Running a scenario as its study asks: the engine runs the batch (or the ensemble) with the
// study's per-run analysis as a post-run hook, then the study reports over the results.
// This is what `armbench run` / `compare` and the fuzz harness call.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runner/batch.h"
#include "runner/ensemble.h"
#include "runner/result_tree.h"
#include "scenario/scenario.h"

namespace armbench {

struct StudyResult {
  std::vector<ChildResult> children;  // one per run (an ensemble: per run, first failure)
  nlohmann::json metrics;             // what metrics.json at the top of the output holds
  std::string report;                 // the study's tables and claims ledger, as printed
  bool any_failed = false;
};

// `options.post_run` hooks run after the study's own analysis. Adds every file to `out`
// (the result tree of the scenario). Throws InputError.
// With options.run_member set (a shard) only those members run and nothing is reported: the
// result holds no metrics and no report (the shard keeps members' values, runner/shard.h).
StudyResult RunStudy(const Scenario& s, BatchOptions options, ResultTree& out);

// The study's report over finished members, as RunStudy makes it after running them; `armbench
// merge` calls these with the values of shards (runner/shard.h).
StudyResult ReportBatch(const Scenario& s, BatchResult b, ResultTree& out);
StudyResult ReportEnsemble(const Scenario& s, EnsembleResult e, ResultTree& out);

}  // namespace armbench
