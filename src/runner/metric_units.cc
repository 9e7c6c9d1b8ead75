#include "runner/metric_units.h"

namespace armbench {

// Every arm armbench accepts has hinge joints only (ResolveArm), so angles are in rad and joint
// torques in N m throughout.
const nlohmann::json& MetricUnits() {
  static const nlohmann::json units = {
      // One run (runner/metrics.cc).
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
      // Observer study (studies/observer/table2.cc).
      {"table2.max_error.linear", "N m"},
      {"table2.max_error.sliding", "N m"},
      {"table2.max_error.improvement_percent", "%"},
      {"table2.rms_error.linear", "N m"},
      {"table2.rms_error.sliding", "N m"},
      {"table2.rms_error.improvement_percent", "%"},
      {"table2.paper.*.linear", "N m"},
      {"table2.paper.*.sliding", "N m"},
      {"table2.paper.*.improvement_percent_printed", "%"},
      {"table2.paper.*.improvement_percent_from_rows", "%"},
      {"table2.velocity.stsmo_rms_error", "rad/s"},
      {"table2.velocity.finite_difference_rms_error", "rad/s"},
      {"table2.velocity.stsmo_roughness", "rad/s"},
      {"table2.velocity.finite_difference_roughness", "rad/s"},
      {"table2.joints_holding.*", "count"},
      // Controller study (studies/controller/study.cc).
      {"report.kappa_g", "N m"},
      {"report.kappa_g_paper", "N m"},
      {"report.runs.*.settling_time", "s"},
      {"report.runs.*.settling_spread", "s"},
      {"report.runs.*.settling_time_all", "s"},
      {"report.runs.*.precision_time", "s"},
      {"report.runs.*.overshoot_percent", "%"},
      {"report.runs.*.iae", "rad s"},
      {"report.runs.*.final_error", "rad"},
      {"report.runs.*.peak_abs_tau_cmd", "N m"},
      {"report.runs.*.fraction_cmd_above_limit", "1"},
      {"report.runs.*.sync_error_max", "rad"},
      {"report.runs.*.bound_eq22", "N m"},
      // Sweep (studies/sweep_summary.cc).
      // Sweeps of ensembles (studies/observer/noise_study.cc): joints per three-valued verdict.
      {"report.rows.*.*.counts.*", "count"},
      // Setpoint draws (studies/controller/draws.cc): claims as fractions of draws.
      {"report.claims.*.draws", "count"},
      {"report.claims.*.holds", "count"},
      {"report.claims.*.failing_replicates", "index"},
      {"report.claims.*.fraction", "1"},
      {"report.claims.*.wilson95", "1"},
      {"report.claims.*.first_failing.draw", "index"},
      {"report.claims.*.first_failing.replicate", "index"},
      {"report.claims.*.first_failing.seed", "seed"},
      {"report.claims.*.first_failing.q0", "rad"},
      {"report.claims.*.first_failing.q_d", "rad"},
      {"report.worst.claims_failing", "count"},
      {"report.worst.draw", "index"},
      {"report.worst.replicate", "index"},
      {"report.worst.seed", "seed"},
      {"report.worst.q0", "rad"},
      {"report.worst.q_d", "rad"},
      // Observer study, further observers and the seed ensemble (studies/observer/table2*.cc).
      {"table2.others.*.max_error", "N m"},
      {"table2.others.*.rms_error", "N m"},
      {"table2_ensemble.replicates", "count"},
      {"table2_ensemble.claims.*.counts.*", "count"},
      {"table2_ensemble.max_error.*", "N m"},
      {"table2_ensemble.rms_error.*", "N m"},
      {"table2_ensemble.max_error.difference.*", "N m"},
      {"table2_ensemble.rms_error.difference.*", "N m"},
      {"table2_ensemble.max_error.improvement_percent", "%"},
      {"table2_ensemble.rms_error.improvement_percent", "%"},
      {"table2_ensemble.velocity_roughness_difference", "rad/s"},
  };
  return units;
}

}  // namespace armbench
