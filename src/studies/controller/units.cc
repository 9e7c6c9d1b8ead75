// SPDX-License-Identifier: MIT
// Units of the controller study's figures in metrics.json (runner/metric_units.h has the run's).
#include "studies/controller/controller_study.h"

namespace armbench {

void ControllerStudyUnits(const nlohmann::json&, nlohmann::json& units) {
  static const nlohmann::json study = {
      // The variants' report (study.cc).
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
      {"report.runs.*.settling_time_matched", "s"},
      {"report.runs.*.settling_time_all_matched", "s"},
      {"report.runs.*.settling_spread_matched", "s"},
      {"report.runs.*.bound_eq22", "N m"},
      // Setpoint draws (draws.cc): claims as fractions of draws.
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
  };
  for (auto it = study.begin(); it != study.end(); ++it) units[it.key()] = it.value();
}

}  // namespace armbench
