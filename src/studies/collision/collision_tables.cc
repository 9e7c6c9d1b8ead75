// SPDX-License-Identifier: MIT
// The collision study's tables (report.html, DIR/tables/): one row per observer, from one run's
// metrics ("collision": point estimates, the false-alarm rate with its Wilson interval) or over
// replicates (the figures' summaries: mean [95 % interval]).
#include "studies/collision/collision_tables.h"

#include <string>

namespace armbench {
using figures::IntervalAt;
using figures::NumberAt;
using figures::ResultTable;
using figures::TableCell;
using figures::Text;
using nlohmann::json;

namespace {

// A number with the interval metrics.json holds beside it at `ci_path` ([low, high]).
TableCell WithInterval(const json& m, const std::string& path, const std::string& ci_path) {
  TableCell c = NumberAt(m, path);
  const json* lo = figures::JsonAt(m, ci_path + "[0]");
  const json* hi = figures::JsonAt(m, ci_path + "[1]");
  if (c.number && lo && hi && lo->is_number() && hi->is_number()) {
    c.interval = true;
    c.low = lo->get<double>(), c.high = hi->get<double>();
    c.low_path = ci_path + "[0]", c.high_path = ci_path + "[1]";
  }
  return c;
}

const char* kColumns[] = {
    "detection rate",           "delay mean [s]",          "false alarms [1/min]", "AUC",
    "isolation, largest joint", "isolation, contact link", "ext err RMS j1 [N m]"};

void AppendSingleRunTable(const json& m, std::vector<ResultTable>& out) {
  const json& c = m["collision"];
  ResultTable t;
  t.id = "collision";
  t.title = "Collision detection of one run (one seed: a point estimate)";
  t.header = {"observer", "estimate", "events scored"};
  for (const char* h : kColumns) t.header.push_back(h);
  for (const auto& [id, o] : c["observers"].items()) {
    const std::string p = "collision.observers." + id + ".";
    t.rows.push_back({Text(id), Text(o.value("estimate", "")), NumberAt(m, p + "events_scored"),
                      NumberAt(m, p + "detection_rate"), NumberAt(m, p + "delay_mean_s"),
                      WithInterval(m, p + "false_alarms_per_min", p + "false_alarms_per_min_ci95"),
                      NumberAt(m, p + "auc"), NumberAt(m, p + "isolation_rate"),
                      NumberAt(m, p + "link_isolation_rate"), NumberAt(m, p + "ext_error_rms[0]")});
  }
  t.note =
      "Thresholds from collision-free calibration runs of their own seeds; false alarms: "
      "blocks of the events' median window length of collision-free test runs with an "
      "alarm, per minute, [95 % Wilson interval]; AUC against those blocks; isolation: the "
      "joint of the largest estimate, or the contact link (last joint above threshold) "
      "against the truth's. docs/collision.md.";
  out.push_back(std::move(t));
}

void AppendEnsembleTable(const json& m, const json& observers, int replicates,
                         std::vector<ResultTable>& out) {
  ResultTable t;
  t.id = "collision_ensemble";
  t.title = "Collision detection over " + std::to_string(replicates) +
            " replicates (mean [95 % interval])";
  t.header = {"observer"};
  for (const char* h : kColumns) t.header.push_back(h);
  auto fig = [&](const std::string& id, const std::string& key) {
    return IntervalAt(m, "figures['collision.observers." + id + "." + key + "']");
  };
  for (const auto& [id, o] : observers.items())
    t.rows.push_back({Text(id), fig(id, "detection_rate"), fig(id, "delay_mean_s"),
                      fig(id, "false_alarms_per_min"), fig(id, "auc"), fig(id, "isolation_rate"),
                      fig(id, "link_isolation_rate"), fig(id, "ext_error_rms[0]")});
  t.note =
      "Each replicate its own seed: sensor noise, random impacts, and its own collision-free "
      "calibration and test runs. Mean over replicates with its 95 % Student-t interval.";
  out.push_back(std::move(t));
}

}  // namespace

void CollisionTables(const json& metrics, std::vector<ResultTable>& out) {
  if (!metrics.is_object()) return;
  if (metrics.contains("collision") && metrics["collision"].is_object() &&
      metrics["collision"].contains("observers")) {
    AppendSingleRunTable(metrics, out);
    return;
  }
  if (!metrics.contains("figures") || !metrics["figures"].is_object()) return;
  // The observer ids from the figures' keys "collision.observers.<id>.detection_rate".
  json observers = json::object();
  int replicates = 0;
  const std::string pre = "collision.observers.", post = ".detection_rate";
  for (const auto& [key, f] : metrics["figures"].items())
    if (key.rfind(pre, 0) == 0 && key.size() > pre.size() + post.size() &&
        key.compare(key.size() - post.size(), post.size(), post) == 0 &&
        key.find_first_of(".[", pre.size()) == key.size() - post.size()) {  // not a curve point
      observers[key.substr(pre.size(), key.size() - pre.size() - post.size())] = true;
      if (f.is_object()) replicates = std::max(replicates, f.value("n", 0));
    }
  if (observers.empty()) return;
  if (replicates == 0) replicates = metrics.value("replicates", 0);
  AppendEnsembleTable(metrics, observers, replicates, out);
}

}  // namespace armbench
