#include "studies/run_study.h"

#include "core/error.h"
#include "runner/ensemble.h"
#include "studies/ensemble_summary.h"
#include "studies/study.h"

namespace armbench {

StudyResult RunStudy(const Scenario& s, BatchOptions options, ResultTree& out) {
  const StudyInfo* study = FindStudy(s.report);
  ARMBENCH_DEMAND(study);  // the schema checked the choice
  if (study->analysis) options.post_run.insert(options.post_run.begin(), study->analysis(s));
  StudyResult result;
  if (s.ensemble) {  // seed / setpoint replicates
    EnsembleResult e = RunEnsembleBatch(s, options, out);
    result.metrics = nlohmann::json::object();
    result.metrics["name"] = s.name;
    result.report = EnsembleReport(s, e, *study, result.metrics, out);
    result.children = std::move(e.children);
    result.any_failed = e.any_failed;
    return result;
  }
  BatchResult b = RunBatch(s, options, out);
  result.metrics = std::move(b.metrics);
  const bool single = b.children.size() == 1 && b.children[0].spec.label.empty();
  // A single run that failed has no report (its metrics say "failed").
  if (study->report && !(single && !b.children[0].failure.empty()))
    result.report = study->report(s, b.children, result.metrics, out);
  result.children = std::move(b.children);
  result.any_failed = b.any_failed;
  return result;
}

}  // namespace armbench
