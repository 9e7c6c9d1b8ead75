// SPDX-License-Identifier: MIT
// `armbench validate`: every check `armbench run` makes before its first step, without running.
// The record-size check depends on whether a run keeps its record, which a run decides from the
// scenario and its command line; validate applies it as `run` with its defaults would: single
// runs and variants keep theirs (timeseries.csv is written), sweep children and replicates only
// when their study's analysis reads it. --video, --no-series and --sweep-series are run-time
// choices validate does not know; `run` makes the same check again before the first step.
#include <cstdio>

#include "cli/commands.h"
#include "cli/video_plan.h"
#include "runner/batch.h"
#include "runner/runner.h"
#include "studies/study.h"

namespace armbench {

namespace {

// Whether `armbench run FILE` (no further options) keeps its runs' full records in memory:
// runner/batch.cc keeps one when it writes the series (BatchOptions::series for a single run or
// a variant, sweep_series for a sweep child, never for a replicate) or a hook reads it.
bool DefaultRunKeepsRecord(const Scenario& parent) {
  const StudyInfo* study = FindStudy(parent.report);
  if (study && study->analysis && study->analysis(parent).needs_record) return true;
  const BatchOptions defaults;
  if (parent.ensemble) return false;
  return parent.sweep.is_null() ? defaults.series : defaults.sweep_series;
}

}  // namespace

int CommandValidate(const std::string& file, const std::vector<std::string>& sets,
                    const std::shared_ptr<const StudyCatalog>& catalog) {
  Scenario s = LoadScenario(file, sets, catalog);
  std::vector<ChildSpec> children = ExpandChildren(s);
  const bool keeps_record = DefaultRunKeepsRecord(s);
  for (const auto& c : children) {
    const Scenario child = ChildScenario(s, c);
    const PreparedRun run = PrepareRun(child);  // builds every plugin
    if (keeps_record) CheckRecordFits(child, run.record_layout.cols);
  }
  ValidateScenarioVideo(s);
  std::printf("%s: ok (%zu run%s, %d joints, model %s)\n", file.c_str(), children.size(),
              children.size() == 1 ? "" : "s", s.n, s.model.c_str());
  return 0;
}

}  // namespace armbench
