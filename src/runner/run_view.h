// What a finished run shows the layers above the engine (studies, clips): the resolved
// scenario, the arm layout, the full-rate record with named columns, the generic metrics and
// the plant model, handed to post-run hooks while the record is still in memory. The engine
// knows nothing of what the hooks do with it.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "disturbances/disturbance_set.h"
#include "model/arm_model.h"
#include "observers/observer.h"
#include "runner/record.h"
#include "scenario/scenario.h"

namespace armbench {

// Valid during the hook only (references into the run being finished).
struct RunView {
  size_t index;                   // the run's position in its batch (children in order)
  const std::string& label;       // the child's label ("" for a single run)
  bool keeps_files;               // false for sweep cells and replicates (no directory)
  const Scenario& scenario;       // the run's resolved scenario (a replicate's, for ensembles)
  const ArmLayout& layout;        // as the MJCF declares it (tau_max even when ignored)
  const Record& record;           // every physics step, columns named by record.layout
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
};

// What a hook adds to the run.
struct RunAnalysis {
  nlohmann::json metrics;  // merged key by key into the run's metrics.json (objects merge)
  nlohmann::json study;    // kept in memory for the batch's report; never written
  // Files for the run's directory (relative name -> content); not written for sweep cells.
  std::map<std::string, std::string> files;
};

// Called once per finished run (and per replicate), possibly on several threads at once.
using PostRunHook = std::function<void(const RunView&, RunAnalysis&)>;

}  // namespace armbench
