// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/number_text.h"
#include "studies/sweep_summary.h"

namespace armbench {
using nlohmann::json;

namespace {

double MeanOfJson(const json& v) {
  double s = 0;
  for (const auto& x : v) s += x.get<double>();
  return v.empty() ? 0 : s / v.size();
}

// The metrics of observer `id` in a run's metrics.json, or nullptr when the run has none.
const json* ObserverMetrics(const json& metrics, const std::string& id) {
  const auto obs = metrics.find("observers");
  if (obs == metrics.end() || !obs->is_object()) return nullptr;
  const auto m = obs->find(id);
  if (m == obs->end() || !m->contains("tau_error_max") || !m->contains("tau_error_rms"))
    return nullptr;
  return &*m;
}

// The header lines of summary.csv (axes, then per observer and joint tau_error_max /
// tau_error_rms, then T1, T2, T4) and of the text table.
void SummaryHeads(const std::vector<std::string>& axes, const std::vector<std::string>& obs_ids,
                  int n, std::ostringstream& csv, std::string& text) {
  for (const auto& a : axes) csv << a << ",";
  csv << "status";
  for (const auto& id : obs_ids)
    for (const char* st : {"tau_error_max", "tau_error_rms"})
      for (int j = 1; j <= n; ++j) csv << "," << id << "." << st << j;
  csv << ",T1_joints,T2_joints,T4_joints\n";
  char buf[256];
  for (const auto& a : axes) {
    std::snprintf(buf, sizeof(buf), "%-12s", a.c_str());
    text += buf;
  }
  for (const auto& id : obs_ids) {
    std::snprintf(buf, sizeof(buf), " %-22s", (id + " max/rms").c_str());
    text += buf;
  }
  text += "  T1 (max)  T2 (rms)  T4 (velocity)\n";
}

// Observer `id`'s cells of one combination: its mean errors (text), every joint's (csv, row);
// "-" where the combination does not run it, "diverged at" where it diverged.
void ObserverCells(const ChildResult& c, const std::string& id, int n, json& row,
                   std::ostringstream& csv, std::string& text) {
  char buf[256];
  const json* m = ObserverMetrics(c.metrics, id);
  if (!m) {  // this combination does not run this observer, or it diverged
    const json* obs = c.metrics.contains("observers") ? &c.metrics["observers"] : nullptr;
    const bool diverged =
        obs && obs->is_object() && obs->contains(id) && obs->at(id).contains("diverged_at_s");
    std::string cell = "-";
    if (diverged)
      cell =
          "diverged at " + FormatForReading(obs->at(id)["diverged_at_s"].get<double>(), 3) + " s";
    std::snprintf(buf, sizeof(buf), " %-22s", cell.c_str());
    text += buf;
    for (int k = 0; k < 2 * n; ++k) csv << ",";
    return;
  }
  std::snprintf(buf, sizeof(buf), " %9s / %-10s",
                FormatForReading(MeanOfJson(m->at("tau_error_max")), 4).c_str(),
                FormatForReading(MeanOfJson(m->at("tau_error_rms")), 4).c_str());
  text += buf;
  for (const char* st : {"tau_error_max", "tau_error_rms"})
    for (const auto& x : m->at(st)) {
      std::snprintf(buf, sizeof(buf), ",%.17g", x.get<double>());
      csv << buf;
    }
  row[id] = {{"tau_error_max", m->at("tau_error_max")}, {"tau_error_rms", m->at("tau_error_rms")}};
}

// One combination's row of the report, of summary.csv and of the text table.
json CombinationRow(const ChildResult& c, const std::vector<std::string>& axes,
                    const std::vector<std::string>& obs_ids, int n, std::ostringstream& csv,
                    std::string& text) {
  char buf[256];
  json row;
  row["axes"] = c.spec.axis_values;
  for (const auto& a : axes) {
    std::snprintf(buf, sizeof(buf), "%-12s", c.spec.axis_values[a].get<std::string>().c_str());
    text += buf;
    csv << c.spec.axis_values[a].get<std::string>() << ",";
  }
  if (!c.failure.empty()) {
    text += " FAILED: " + c.failure + "\n";
    csv << "failed\n";
    row["failed"] = c.failure;
    return row;
  }
  csv << "ok";
  for (const auto& id : obs_ids) ObserverCells(c, id, n, row, csv, text);
  if (c.metrics.contains("table2")) {
    const json& held = c.metrics["table2"]["joints_holding"];
    for (const char* id : {"T1", "T2", "T4"}) {
      const int k = held[id].get<int>();
      row[id] = k == n;
      std::snprintf(buf, sizeof(buf), "  %d of %d%s ", k, n, k == n ? "*" : " ");
      text += buf;
      csv << "," << k;
    }
  } else {
    csv << ",,,";
  }
  csv << "\n";
  text += "\n";
  return row;
}

}  // namespace

std::string SweepSummary(const Scenario& parent, const std::vector<ChildResult>& runs,
                         json& metrics, ResultTree& out) {
  json report;
  std::vector<std::string> axes;
  for (const auto& a : parent.sweep["axes"]) axes.push_back(a["name"]);
  std::string text =
      "Sweep " + parent.name + ": " + std::to_string(runs.size()) + " combinations\n";
  std::ostringstream csv;  // a file of the result tree (runner/result_tree.h)
  // Every observer of any combination, in order of first appearance: an axis may change the
  // observer list itself (a combination without observers has empty cells in its row).
  std::vector<std::string> obs_ids;
  for (const auto& c : runs)
    for (const auto& o : c.scenario.observers)
      if (std::find(obs_ids.begin(), obs_ids.end(), o.id) == obs_ids.end()) obs_ids.push_back(o.id);
  const int n = parent.n;
  SummaryHeads(axes, obs_ids, n, csv, text);
  json rows = json::array();
  for (const auto& c : runs) rows.push_back(CombinationRow(c, axes, obs_ids, n, csv, text));
  text +=
      "(T1/T2: joints where the sliding-mode max/RMS torque error is below the linear one; T4: "
      "joints\n"
      " where the STSMO velocity estimate is smoother than the finite difference; * = every "
      "joint)\n";
  report["rows"] = rows;
  metrics["report"] = report;
  out.Add("summary.csv", csv.str());
  return text;
}

}  // namespace armbench
