// SPDX-License-Identifier: MIT
#include "video/run_track.h"

#include <cmath>

namespace armbench::video {
namespace {

void Label(const RunView& run, const std::string& scenario_name, Track& t) {
  t.label = run.label.empty() ? scenario_name : scenario_name + " / " + run.label;
  t.subtitle = "controller " + run.scenario.controller.kind;
  if (run.record.layout.tau_ext >= 0 && !run.scenario.observers.empty()) {  // disturbances
    t.columns = {"tau_ext [N m]"};
    for (const auto& o : run.scenario.observers) t.columns.push_back(o.id);
  } else if (run.scenario.observers.empty()) {
    t.columns = {"e [rad]", "tau [N m]"};
  } else {
    t.columns = {"tau [N m]"};
    for (const auto& o : run.scenario.observers) t.columns.push_back(o.id);
  }
  for (size_t k = 0; k < t.columns.size(); ++k)
    if (t.columns[k].rfind("tau", 0) == 0) {
      t.limit_column = static_cast<int>(k);
      const auto& m = run.layout.tau_max;
      t.limits.assign(m.data(), m.data() + m.size());
      break;
    }
}

void Capture(const Record& r, long k, bool observers, Frame& f) {
  const RecordLayout& L = r.layout;
  const double* row = r.Row(k);
  const int n = L.n;
  f.t = row[L.t];
  std::copy(row + L.q, row + L.q + n, f.qpos.begin());
  const size_t cols = f.values.size() / n;
  for (int j = 0; j < n; ++j) {
    double* v = f.values.data() + j * cols;
    if (L.tau_ext >= 0 && observers) {  // the true external torque and each estimate of it
      v[0] = row[L.tau_ext + j];
      for (size_t i = 0; i < L.tau_ext_hat.size(); ++i) v[1 + i] = row[L.tau_ext_hat[i] + j];
    } else if (!observers) {
      v[0] = row[L.e + j];
      v[1] = row[L.tau + j];
    } else {
      v[0] = row[L.tau + j];
      for (size_t i = 0; i < L.tau_hat.size(); ++i) v[1 + i] = row[L.tau_hat[i] + j];
    }
  }
}

}  // namespace

Track TrackOfRun(const RunView& run, const std::string& scenario_name, double fps) {
  const Scenario& s = run.scenario;
  Track t;
  t.model_holder = run.plant;
  t.model = run.plant.get();
  Label(run, scenario_name, t);
  if (run.setpoint) t.ghost_qpos.assign(run.setpoint->data(), run.setpoint->data() + s.n);
  // Frame i at the step nearest i / fps (each step at most once, in order).
  const long n_frames = static_cast<long>(std::floor(s.duration * fps + 1e-9)) + 1;
  t.frames.resize(n_frames);
  for (auto& f : t.frames) {
    f.qpos.assign(run.plant->nq, 0.0);
    f.values.assign(s.n * t.columns.size(), 0.0);
  }
  long next = 0;
  for (long k = 0; k < run.record.rows && next < n_frames; ++k)
    if (k == std::lround(next / fps / s.timestep))
      Capture(run.record, k, !s.observers.empty(), t.frames[next++]);
  t.frames.resize(next);
  return t;
}

}  // namespace armbench::video
