// SPDX-License-Identifier: MIT
// Units of the observer study's figures in metrics.json (runner/metric_units.h has the run's).
#include "studies/observer/observer_study.h"

namespace armbench {

void ObserverStudyUnits(const nlohmann::json&, nlohmann::json& units) {
  static const nlohmann::json study = {
      // Table 2 of one run (table2.cc).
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
      // Further observers and the seed ensemble (table2.cc, table2_ensemble.cc).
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
      {"table2_ensemble.paper.*.baseline", "N m"},
      {"table2_ensemble.paper.*.proposed", "N m"},
      {"table2_ensemble.paper.*.improvement_percent", "%"},
      {"table2_ensemble.comparisons.*.counts.*", "count"},
      // Sweeps of ensembles (noise_study.cc): joints per three-valued verdict.
      {"report.rows.*.*.counts.*", "count"},
  };
  for (auto it = study.begin(); it != study.end(); ++it) units[it.key()] = it.value();
}

}  // namespace armbench
