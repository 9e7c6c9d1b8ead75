// The per-run figures of metrics.json, computed from the full-rate record after the run.
#pragma once

#include <nlohmann/json.hpp>

#include "runner/record.h"
#include "runner/runner.h"

namespace armbench {

// Tracking error, torque peaks and limit use, each observer's torque/velocity error over the
// metrics window, and for setpoint runs the regulation figures (settling, overshoot, IAE,
// final error, synchronization error). Layout documented in the README.
nlohmann::json ComputeMetrics(const PreparedRun& run, const Record& record);

}  // namespace armbench
