// The per-run figures of metrics.json, computed from the full-rate record after the run.
#pragma once

#include <nlohmann/json.hpp>

#include "runner/record.h"
#include "runner/runner.h"

namespace armbench {

// Observer torque estimates are scored against the torque applied one physics step earlier:
// tau_hat in row k (after the observer consumed q(t_k)) against tau in row k - 1, the torque
// applied over [t_{k-1}, t_k] and so the last one the measured angle can reveal. Velocity
// estimates are scored against the true velocity of the same row.
inline constexpr int kObserverTorqueLag = 1;

// Tracking error, torque peaks and limit use, each observer's torque/velocity error over the
// metrics window, and for setpoint runs the regulation figures (settling, overshoot, IAE,
// final error). A study adds its own figures (e.g. the controller study's synchronization
// error) through a post-run hook. Layout documented in the README.
nlohmann::json ComputeMetrics(const PreparedRun& run, const Record& record);

}  // namespace armbench
