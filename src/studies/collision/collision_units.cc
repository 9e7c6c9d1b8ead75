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
      {"collision.observers.*.threshold", "N m"},
      {"collision.observers.*.events_scored", "count"},
      {"collision.observers.*.detected", "count"},
      {"collision.observers.*.detection_rate", "1"},
      {"collision.observers.*.delay_mean_s", "s"},
      {"collision.observers.*.delay_max_s", "s"},
      {"collision.observers.*.delay_per_joint_s", "s"},
      {"collision.observers.*.false_alarms", "count"},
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
