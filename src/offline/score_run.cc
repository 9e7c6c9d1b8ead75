// SPDX-License-Identifier: MIT
#include "offline/score_run.h"

#include <map>
#include <memory>
#include <utility>

#include "core/error.h"
#include "runner/metrics.h"

namespace armbench {

EstimatesTimeBase RunTimeBase(const Scenario& s) {
  EstimatesTimeBase b;
  b.rows = s.steps;
  b.timestep = s.timestep;
  b.joints = s.n;
  return b;
}

Scenario WithExternalObserver(Scenario s, const std::string& id) {
  PluginConfig external;
  external.kind = kExternalObserverKind;
  external.id = id;
  s.observers.push_back(external);
  return s;
}

Record AppendExternalObserver(PreparedRun& run, const Record& record, const std::string& id,
                              const ExternalEstimates& est) {
  const RecordLayout& old = record.layout;
  ARMBENCH_DEMAND(est.rows == record.rows && est.joints == old.n && old.tau_ext < 0);
  std::vector<std::string> ids = old.observer_ids;
  ids.push_back(id);
  Record out;
  out.layout = RecordLayout::Make(old.n, ids, old.signal_names, /*external_torque=*/false);
  out.rows = record.rows;
  out.data.assign(static_cast<size_t>(out.rows) * out.layout.cols, 0.0);
  std::map<std::string, int> from;
  for (int c = 0; c < old.cols; ++c) from[old.names[c]] = c;
  const int n = old.n, tau_hat = out.layout.tau_hat.back(), qd_hat = out.layout.qd_hat.back();
  for (long k = 0; k < out.rows; ++k) {
    double* row = out.Row(k);
    const double* src = record.Row(k);
    for (int c = 0; c < out.layout.cols; ++c) {
      auto it = from.find(out.layout.names[c]);
      if (it != from.end()) row[c] = src[it->second];
    }
    for (int j = 0; j < n; ++j) {
      row[tau_hat + j] = est.tau_hat[k * n + j];
      if (est.has_qd_hat()) row[qd_hat + j] = est.qd_hat[k * n + j];
    }
  }
  run.scenario = WithExternalObserver(std::move(run.scenario), id);
  run.record_layout = out.layout;
  return out;
}

ScoredRun ScoreExternalEstimates(const Scenario& s, const std::vector<PostRunHook>& hooks,
                                 const std::string& id, const ExternalEstimates& est, size_t index,
                                 bool keeps_files) {
  PreparedRun run = PrepareRun(s);
  RunOutput o = ExecuteRun(run);
  ScoredRun scored;
  auto record = std::make_shared<const Record>(AppendExternalObserver(run, o.record, id, est));
  AnalyzedRun& a = scored.analysis;
  a.metrics = ComputeMetrics(run, *record);
  if (!est.has_qd_hat())
    for (const char* k : {"qd_error_max", "qd_error_rms"}) a.metrics["observers"][id].erase(k);
  RunPostRunHooks(hooks, MakeRunView(run, index, "", keeps_files, *record, a.metrics), a.metrics,
                  a.study, a.files);
  if (keeps_files) a.record = std::move(record);
  scored.scenario = run.scenario;
  scored.layout = run.layout;
  return scored;
}

}  // namespace armbench
