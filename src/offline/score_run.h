// SPDX-License-Identifier: MIT
// Scoring an estimate computed outside armbench against a run's ground truth, with the code
// that scores a built-in observer: the run is executed again from its resolved scenario (same
// scenario and seed, identical numbers), its record gets the external estimate as the columns
// of one more observer, and the generic metrics (runner/metrics.h) and the study's post-run
// hooks read that record as they read a run's own.
#pragma once

#include <string>
#include <vector>

#include "offline/estimates_csv.h"
#include "runner/batch.h"
#include "runner/runner.h"

namespace armbench {

// The observer kind an external estimate is listed under in metrics.json.
inline constexpr const char* kExternalObserverKind = "external";

// `s` with observer `id` of kind "external" appended (last, so the run's own keep their
// positions).
Scenario WithExternalObserver(Scenario s, const std::string& id);

// What an estimates file of run `s` must match.
EstimatesTimeBase RunTimeBase(const Scenario& s);

// `record` (of the executed `run`) with the columns of observer `id` appended from `est`
// (qd_hat zero when the file has none), and `id` appended to run.scenario.observers and
// run.record_layout: after this, the run looks as if `id` had ridden on it.
Record AppendExternalObserver(PreparedRun& run, const Record& record, const std::string& id,
                              const ExternalEstimates& est);

struct ScoredRun {
  Scenario scenario;     // the run's, with observer `id` (kind "external") appended
  ArmLayout layout;      // as the MJCF declares it
  AnalyzedRun analysis;  // metrics, study, files, as ExecuteAndAnalyze gives them
};

// Executes `s`, appends `est` as observer `id` and scores it: MetricsAccumulator over the
// record, then `hooks` (index, label, keeps_files as for ExecuteAndAnalyze; with keeps_files
// the record, external columns included, is kept in analysis.record). An estimate
// without qd_hat has no qd_error_* figures. Throws RunFailed when the rerun fails.
ScoredRun ScoreExternalEstimates(const Scenario& s, const std::vector<PostRunHook>& hooks,
                                 const std::string& id, const ExternalEstimates& est, size_t index,
                                 bool keeps_files);

}  // namespace armbench
