// SPDX-License-Identifier: MIT
// The collision study's entry in the study table (report "collision"): per run with
// disturbances, the collision-detection and external-torque figures of every observer
// (collision_metrics.h); the printed table per run, or over replicates (collision_report.h).
#include "studies/study.h"
#include "core/error.h"
#include "studies/collision/collision_clip.h"
#include "studies/collision/collision_figures.h"
#include "studies/collision/collision_metrics.h"
#include "studies/collision/collision_report.h"
#include "studies/collision/collision_tables.h"
#include "studies/collision/collision_units.h"
#include "studies/collision/detection_config.h"

namespace armbench {
using nlohmann::json;

namespace {

void CollisionAccepts(const Scenario& s, const std::string& file) {
  if (s.disturbances.empty() || s.observers.empty())
    throw InputError(file, "report",
                     "collision needs disturbances and at least one observer; this scenario has " +
                         std::string(s.disturbances.empty() ? "no disturbances" : "no observer"));
}

PostRunHook CollisionAnalysis(const Scenario&) {
  return [](const RunView& run, RunAnalysis& out) {
    if (run.record.layout.tau_ext >= 0)
      out.metrics["collision"] = CollisionMetrics(run, run.record);
  };
}

std::string CollisionReport(const Scenario& parent, const std::vector<ChildResult>& runs,
                            json& metrics, ResultTree&) {
  if (runs.size() == 1 && runs[0].spec.label.empty())
    return metrics.contains("collision") ? FormatCollisionTable(metrics["collision"], parent.name)
                                         : "";
  std::string text;
  for (const auto& c : runs)
    if (c.failure.empty() && c.metrics.contains("collision"))
      text +=
          "== " + c.spec.label + "\n" + FormatCollisionTable(c.metrics["collision"], c.spec.label);
  return text;
}

// Over replicates: the table from the figures' summaries (mean, 95 % interval).
std::string CollisionEnsembleRun(const armbench::EnsembleRun& r, json& m) {
  const json* first = nullptr;
  for (const auto& x : r.metrics)
    if (!first && x.is_object() && x.contains("collision")) first = &x;
  return first ? CollisionEnsembleTable(m["figures"], *first, r.metrics.size()) : "";
}

}  // namespace

const StudyInfo& CollisionStudyInfo() {
  static const StudyInfo info{
      "collision",
      "collision study: detection rate, delay, false alarms, AUC, isolation and external-torque "
      "error per observer",
      &CollisionAccepts,
      "collision",
      &CollisionAnalysis,
      &CollisionReport,
      &CollisionEnsembleRun,
      nullptr,
      &CollisionFigures,
      &CollisionUnits,
      &CollisionTables,
      {"scenarios/er3_collision.json", "scenarios/er3_external_steps.json"},
      {},
      {},
      "Collision detection with the observers (ER3)",
      [](const nlohmann::json& m, video::Track& t) {
        if (m.contains("collision")) MarkDetections(m["collision"], t);
      },
      {},
      {DetectionSection()}};
  return info;
}

}  // namespace armbench
