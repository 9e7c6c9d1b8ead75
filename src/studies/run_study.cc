// SPDX-License-Identifier: MIT
#include "studies/run_study.h"

#include "core/error.h"
#include "runner/ensemble.h"
#include "studies/ensemble_summary.h"
#include "studies/roundoff_check.h"
#include "studies/study.h"

namespace armbench {

namespace {

const StudyInfo& StudyOf(const Scenario& s) {
  const StudyInfo* study = FindStudy(s.report);
  ARMBENCH_DEMAND(study);  // the schema checked the choice
  return *study;
}

}  // namespace

StudyResult RunStudy(const Scenario& s, BatchOptions options, ResultTree& out) {
  const StudyInfo& study = StudyOf(s);
  if (study.analysis) options.post_run.insert(options.post_run.begin(), study.analysis(s));
  const bool shard = static_cast<bool>(options.run_member);
  if (s.ensemble) {  // seed / setpoint replicates
    EnsembleResult e = RunEnsembleBatch(s, options, out);
    if (shard) return {};
    return ReportEnsemble(s, std::move(e), out);
  }
  BatchResult b = RunBatch(s, options, out);
  if (shard) return {};
  if (SectionOf<RoundoffCheckConfig>(s).runs > 0 && b.children.size() == 1 && b.children[0].failure.empty()) {
    BatchOptions copies = options;  // the copies get the study's analysis only (no clip hooks)
    copies.post_run.clear();
    if (study.analysis) copies.post_run.push_back(study.analysis(s));
    copies.member_done = nullptr;
    b.metrics["roundoff_check"] = RunRoundoffCheck(s, copies, b.metrics);
  }
  return ReportBatch(s, std::move(b), out);
}

StudyResult ReportEnsemble(const Scenario& s, EnsembleResult e, ResultTree& out) {
  StudyResult result;
  result.metrics = nlohmann::json::object();
  result.metrics["name"] = s.name;
  result.report = EnsembleReport(s, e, StudyOf(s), result.metrics, out);
  result.children = std::move(e.children);
  result.any_failed = e.any_failed;
  return result;
}

StudyResult ReportBatch(const Scenario& s, BatchResult b, ResultTree& out) {
  const StudyInfo& study = StudyOf(s);
  StudyResult result;
  result.metrics = std::move(b.metrics);
  const bool single = b.children.size() == 1 && b.children[0].spec.label.empty();
  // A single run that failed has no report (its metrics say "failed").
  if (study.report && !(single && !b.children[0].failure.empty()))
    result.report = study.report(s, b.children, result.metrics, out);
  if (result.metrics.contains("roundoff_check"))
    result.report += FormatRoundoffCheck(result.metrics["roundoff_check"]);
  result.children = std::move(b.children);
  result.any_failed = b.any_failed;
  return result;
}

}  // namespace armbench
