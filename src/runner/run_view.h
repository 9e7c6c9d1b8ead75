// SPDX-License-Identifier: MIT
// What a finished run shows the layers above the engine (studies, clips): the resolved
// scenario, the arm layout, the full-rate record with named columns (when the run kept it),
// the generic metrics and the plant model, handed to post-run hooks while the record is still
// in memory. The engine knows nothing of what the hooks do with it.
//
// A run keeps its record only when a time series is written or a hook says it reads the
// record (PostRunHook::needs_record); otherwise a hook computes its figures while the run
// steps, through its own RowAccumulator (PostRunHook::stream), and the run's memory does not
// depend on its duration.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "controllers/controller.h"
#include "disturbances/disturbance_set.h"
#include "model/arm_model.h"
#include "observers/observer.h"
#include "runner/record.h"
#include "runner/row_stream.h"
#include "runner/runner.h"
#include "scenario/scenario.h"

namespace armbench {

// Valid during the hook only (references into the run being finished).
struct RunView {
  size_t index;              // the run's position in its batch (children in order)
  const std::string& label;  // the child's label ("" for a single run)
  bool keeps_files;          // false for sweep cells and replicates (no directory)
  const Scenario& scenario;  // the run's resolved scenario (a replicate's, for ensembles)
  const ArmLayout& layout;   // as the MJCF declares it (tau_max even when ignored)
  // Every physics step, columns named by record.layout; rows = 0 when the run kept no record
  // (only hooks with needs_record may rely on the rows).
  const Record& record;
  const nlohmann::json& metrics;  // the generic metrics (runner/metrics.h)
  // Rows between an observer's tau_hat and the applied tau it is scored against in metrics.json
  // (runner/metrics.h), so a study's own figures align the same way.
  int observer_torque_lag;
  std::shared_ptr<const mjModel> plant;     // read-only, shared: may be kept past the hook
  std::optional<Eigen::VectorXd> setpoint;  // q_d when the reference is a set-point
  // A-priori properties of the run's plugins only (e.g. TorqueBound, ExternalTorqueResidual
  // present or not); never stepped here.
  const Controller& controller;
  const std::vector<std::unique_ptr<Observer>>& observers;
  const DisturbanceSet& disturbances;  // the run's scheduled disturbances (empty: none)
  // The accumulator this hook's `stream` made for the run (fed every row); null without one.
  RowAccumulator* stream = nullptr;
};

// What a hook adds to the run.
struct RunAnalysis {
  nlohmann::json metrics;  // merged key by key into the run's metrics.json (objects merge)
  nlohmann::json study;    // kept in memory for the batch's report; never written
  // Files for the run's directory (relative name -> content); not written for sweep cells.
  std::map<std::string, std::string> files;
};

// A hook's per-run state, made before the run steps (on the run's thread); null: none.
using RowStreamFactory = std::function<std::unique_ptr<RowAccumulator>(const PreparedRun&)>;

// Called once per finished run (and per replicate), possibly on several threads at once.
// A bare function converts to a hook that reads the full record (the safe default); a study
// whose figures stream says so with needs_record = false and a `stream`.
struct PostRunHook {
  std::function<void(const RunView&, RunAnalysis&)> finish;
  bool needs_record = true;  // reads RunView::record: the runner keeps it for this hook
  RowStreamFactory stream;   // optional

  PostRunHook() = default;
  template <class F,
            class = std::enable_if_t<!std::is_same_v<std::decay_t<F>, PostRunHook> &&
                                     std::is_invocable_v<const F&, const RunView&, RunAnalysis&>>>
  PostRunHook(F f) : finish(std::move(f)) {}  // NOLINT: implicit, a hook from a function
  void operator()(const RunView& run, RunAnalysis& out) const { finish(run, out); }
};

}  // namespace armbench
