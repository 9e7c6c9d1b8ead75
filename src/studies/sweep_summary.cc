#include <cmath>
#include <cstdio>
#include <sstream>

#include "studies/sweep_summary.h"

namespace armbench {
using nlohmann::json;

namespace {

double Mean(const json& v) {
  double s = 0;
  for (const auto& x : v) s += x.get<double>();
  return v.empty() ? 0 : s / v.size();
}

}  // namespace

std::string SweepSummary(const Scenario& parent, const std::vector<ChildResult>& runs,
                         json& metrics, ResultTree& out) {
  json report;
  std::vector<std::string> axes;
  for (const auto& a : parent.sweep["axes"]) axes.push_back(a["name"]);
  std::string text =
      "Sweep " + parent.name + ": " + std::to_string(runs.size()) + " combinations\n";
  char buf[256];
  std::ostringstream csv;  // a file of the result tree (runner/result_tree.h)
  // CSV header: axes, then per observer and joint tau_error_max / tau_error_rms, then T1, T2.
  std::vector<std::string> obs_ids;
  for (const auto& o : runs.front().scenario.observers) obs_ids.push_back(o.id);
  const int n = parent.n;
  for (const auto& a : axes) csv << a << ",";
  csv << "status";
  for (const auto& id : obs_ids)
    for (const char* st : {"tau_error_max", "tau_error_rms"})
      for (int j = 1; j <= n; ++j) csv << "," << id << "." << st << j;
  csv << ",T1_joints,T2_joints,T4_joints\n";

  for (const auto& a : axes) {
    std::snprintf(buf, sizeof(buf), "%-12s", a.c_str());
    text += buf;
  }
  for (const auto& id : obs_ids) {
    std::snprintf(buf, sizeof(buf), " %-22s", (id + " max/rms").c_str());
    text += buf;
  }
  text += "  T1 (max)  T2 (rms)  T4 (velocity)\n";
  json rows = json::array();
  for (const auto& c : runs) {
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
      rows.push_back(row);
      continue;
    }
    csv << "ok";
    for (const auto& id : obs_ids) {
      const json& m = c.metrics["observers"][id];
      std::snprintf(buf, sizeof(buf), " %9.4f / %-10.4f", Mean(m["tau_error_max"]),
                    Mean(m["tau_error_rms"]));
      text += buf;
      for (const char* st : {"tau_error_max", "tau_error_rms"})
        for (const auto& x : m[st]) {
          std::snprintf(buf, sizeof(buf), ",%.17g", x.get<double>());
          csv << buf;
        }
      row[id] = {{"tau_error_max", m["tau_error_max"]}, {"tau_error_rms", m["tau_error_rms"]}};
    }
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
    rows.push_back(row);
  }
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
