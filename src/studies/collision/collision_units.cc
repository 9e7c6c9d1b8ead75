// SPDX-License-Identifier: MIT
#include "studies/collision/collision_units.h"

namespace armbench {

bool HasCollisionMetrics(const nlohmann::json& m) {
  if (!m.is_object()) return false;
  if (m.contains("collision")) return true;
  if (m.contains("figures") && m.at("figures").is_object())
    for (auto it = m.at("figures").begin(); it != m.at("figures").end(); ++it)
      if (it.key().rfind("collision.", 0) == 0) return true;
  if (m.contains("runs") && m.at("runs").is_object())
    for (const auto& r : m.at("runs"))
      if (HasCollisionMetrics(r)) return true;
  return false;
}

void CollisionUnits(const nlohmann::json& metrics, nlohmann::json& units) {
  if (!HasCollisionMetrics(metrics)) return;
  static const nlohmann::json collision = {
      {"collision.events", "count"},
      {"collision.event_free_s", "s"},
      {"collision.guard_s", "s"},
      {"collision.windows.*.onset", "s"},
      {"collision.windows.*.end", "s"},
      {"collision.windows.*.joint", "index"},
      {"collision.windows.*.first_row", "index"},
      {"collision.windows.*.end_row", "index"},
      {"collision.windows.*.window_end_row", "index"},
      {"collision.windows.*.acts_on", "index"},
      {"collision.events_masked", "count"},
      {"collision.event_rows", "count"},
      {"collision.guard_rows", "count"},
      {"collision.event_free_rows", "count"},
      {"collision.act_fraction", "1"},
      {"collision.calibration.runs", "count"},
      {"collision.calibration.seeds", "seed"},
      {"collision.calibration.scored_s", "s"},
      {"collision.test.runs", "count"},
      {"collision.test.seeds", "seed"},
      {"collision.test.scored_s", "s"},
      {"collision.test.block_s", "s"},
      {"collision.test.blocks", "count"},
      {"collision.threshold_scales", "1"},
      {"collision.observers.*.false_alarms_per_min_ci95", "1/min"},
      {"collision.observers.*.false_alarm_onsets", "count"},
      {"collision.observers.*.event_free_alarm_onsets", "count"},
      {"collision.observers.*.operating_curve.*.scale", "1"},
      {"collision.observers.*.operating_curve.*.detection_rate", "1"},
      {"collision.observers.*.operating_curve.*.delay_mean_s", "s"},
      {"collision.observers.*.operating_curve.*.delay_with_misses_s", "s"},
      {"collision.observers.*.operating_curve.*.false_alarms_per_min", "1/min"},
      {"collision.observers.*.operating_curve.*.false_alarms_per_min_ci95", "1/min"},
      {"collision.observers.*.link_isolation_rate", "1"},
      {"collision.observers.*.per_event.*.score", "1"},
      {"collision.observers.*.per_event.*.link", "index"},
      {"collision.observers.*.per_event.*.link_estimated", "index"},
      {"collision.observers.*.threshold", "N m"},
      {"collision.observers.*.events_scored", "count"},
      {"collision.observers.*.detected", "count"},
      {"collision.observers.*.detection_rate", "1"},
      {"collision.observers.*.delay_mean_s", "s"},
      {"collision.observers.*.delay_max_s", "s"},
      {"collision.observers.*.delay_per_joint_s", "s"},
      {"collision.observers.*.false_alarms", "count"},  // test blocks with an alarm
      {"collision.observers.*.false_alarms_per_min", "1/min"},
      {"collision.observers.*.auc", "1"},
      {"collision.observers.*.roc.fpr", "1"},
      {"collision.observers.*.roc.tpr", "1"},
      {"collision.observers.*.roc.threshold_scale", "1"},
      {"collision.observers.*.isolation_rate", "1"},
      {"collision.observers.*.ext_error_max", "N m"},
      {"collision.observers.*.ext_error_rms", "N m"},
      {"collision.observers.*.per_event.*.delay", "s"},
      {"collision.observers.*.per_event.*.onset", "s"},
  };
  for (auto it = collision.begin(); it != collision.end(); ++it) units[it.key()] = it.value();
}

}  // namespace armbench
