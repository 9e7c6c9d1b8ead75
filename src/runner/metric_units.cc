// SPDX-License-Identifier: MIT
#include "runner/metric_units.h"

namespace armbench {

// Every arm armbench accepts has hinge joints only (ResolveArm), so angles are in rad and joint
// torques in N m throughout.
const nlohmann::json& MetricUnits() {
  static const nlohmann::json units = {
      {"steps", "count"},
      {"metrics_from", "s"},
      {"tracking.max_abs_error", "rad"},
      {"tracking.rms_error", "rad"},
      {"torque.peak_abs", "N m"},
      {"torque.peak_abs_cmd", "N m"},
      {"torque.tau_max", "N m"},
      {"torque.fraction_cmd_above_limit", "1"},
      {"observers.*.tau_error_max", "N m"},
      {"observers.*.tau_error_rms", "N m"},
      {"observers.*.qd_error_max", "rad/s"},
      {"observers.*.qd_error_rms", "rad/s"},
      {"setpoint.initial_error", "rad"},
      {"setpoint.settling_time", "s"},
      {"setpoint.settling_spread", "s"},
      {"setpoint.settling_time_all", "s"},
      {"setpoint.precision_time", "s"},
      {"setpoint.overshoot", "rad"},
      {"setpoint.overshoot_percent", "%"},
      {"setpoint.iae", "rad s"},
      {"setpoint.final_error", "rad"},
      {"setpoint.sync_error_max", "rad"},
      {"setpoint.settling_matched.settling_time", "s"},
      {"setpoint.settling_matched.settling_time_all", "s"},
      {"setpoint.settling_matched.settling_spread", "s"},
  };
  return units;
}

}  // namespace armbench
