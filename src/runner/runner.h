// SPDX-License-Identifier: MIT
// Preparing and executing one run of a scenario (no variants/sweep: see batch.h).
// PrepareRun does all the work that may fail on bad input — loading models, building and
// validating every plugin — so a bad name or parameter fails at load, not at step 10,000.
// ExecuteRun then steps the plant; it fails only when the simulation does (RunFailed).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "controllers/controller.h"
#include "disturbances/disturbance_set.h"
#include "model/arm_model.h"
#include "observers/observer.h"
#include "references/reference.h"
#include "runner/record.h"
#include "runner/row_stream.h"
#include "scenario/scenario.h"

namespace armbench {

struct PreparedRun {
  Scenario scenario;
  // The plant, with the scenario's timestep, integrator and limits applied; shared read-only
  // with every run of the same plant (Scenario::models). The run's mjData is ExecuteRun's.
  std::shared_ptr<const mjModel> model;
  ArmLayout layout;  // as the MJCF declares it (tau_max even when limits are ignored)
  std::unique_ptr<Reference> reference;
  std::unique_ptr<Controller> controller;
  std::vector<std::unique_ptr<Observer>> observers;
  RecordLayout record_layout;
  long steps = 0;
  // The rigid-body evaluators of the plugins' nominal models, one per distinct rigid body
  // (MJCF path, mass scale): plugins with the same one share it (model/nominal_dynamics.h).
  std::vector<std::shared_ptr<RigidBodyEvaluator>> evaluators;
  DisturbanceSet disturbances;  // resolved and drawn for this run's seed; empty = none
};

// Throws InputError.
PreparedRun PrepareRun(const Scenario& s);

// Builds a plugin's nominal model from its config (exposed for reports and tests), with a
// private rigid-body evaluator.
std::unique_ptr<NominalDynamics> BuildNominal(const NominalConfig& c, const Scenario& s);

// Rigid-body evaluators by (MJCF path, mass scale, armature scale), shared by the plugins of one
// run.
using EvaluatorCache =
    std::map<std::tuple<std::string, double, double>, std::shared_ptr<RigidBodyEvaluator>>;
// As above, reusing (or adding to `cache`) the evaluator of the same rigid body.
std::unique_ptr<NominalDynamics> BuildNominal(const NominalConfig& c, const Scenario& s,
                                              EvaluatorCache& cache);

// Called between two physics steps with the plant's model and data (tests use it to call
// mj_forward between steps and prove the results do not change).
using BetweenSteps = std::function<void(const mjModel*, mjData*)>;

struct RunOutput {
  Record record;  // every row; without keep_record only the layout (rows = 0)
};

struct ExecuteOptions {
  // Keep the full-rate record (timeseries.csv, figures from the series, clips). Without it the
  // run writes each row into one scratch row and its memory does not depend on its duration.
  bool keep_record = true;
  // Fed every completed row, in order, during the run (runner/row_stream.h).
  std::vector<RowAccumulator*> accumulators;
  BetweenSteps between_steps;
};

// Steps the run to the end. Throws RunFailed on NaN/Inf state or any MuJoCo warning, naming
// the time and the cause. A PreparedRun is executed at most once.
RunOutput ExecuteRun(PreparedRun& run, const ExecuteOptions& options);
// The same, keeping the record.
RunOutput ExecuteRun(PreparedRun& run, const BetweenSteps& between_steps = nullptr);

}  // namespace armbench
