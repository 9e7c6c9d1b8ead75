// SPDX-License-Identifier: MIT
// The controller study over setpoint draws as a paper prints it, from metrics.json: each
// claim's rate with its Wilson interval and the draws that break it; each controller's headline
// metrics per joint, mean [95 % interval] over the draws.
#include <string>

#include "studies/controller/controller_study.h"

namespace armbench {
using figures::IntervalAt;
using figures::NumberAt;
using figures::ResultTable;
using figures::TableCell;
using figures::Text;
using nlohmann::json;

namespace {

// The Wilson interval is stored as [low, high] beside the fraction.
TableCell Rate(const json& m, const std::string& claim) {
  TableCell c = NumberAt(m, claim + ".fraction");
  const json* w = figures::JsonAt(m, claim + ".wilson95");
  if (c.number && w && w->is_array() && w->size() == 2) {
    c.interval = true;
    c.low = (*w)[0].get<double>(), c.high = (*w)[1].get<double>();
    c.low_path = claim + ".wilson95[0]", c.high_path = claim + ".wilson95[1]";
  }
  return c;
}

void ClaimsTable(const json& m, std::vector<ResultTable>& out) {
  const json& claims = m["report"]["claims"];
  ResultTable r;
  r.id = "claims_over_draws";
  r.title = "Controller claims over " + std::to_string(m["report"]["claims"][0].value("draws", 0)) +
            " setpoint draws: the fraction of draws where each holds [95 % Wilson interval]";
  r.header = {"claim", "statement", "holds on", "of draws", "fraction", "verdict",
              "first failing replicate"};
  for (size_t i = 0; i < claims.size(); ++i) {
    const std::string p = "report.claims[" + std::to_string(i) + "]";
    const json& c = claims[i];
    TableCell v = Text(c.value("verdict", "-"));
    v.verdict = v.text;
    r.rows.push_back({Text(c.value("id", "")), Text(c.value("claim", "")), NumberAt(m, p + ".holds"),
                      NumberAt(m, p + ".draws"), Rate(m, p), v,
                      c.contains("first_failing") ? NumberAt(m, p + ".first_failing.replicate")
                                                  : Text("none")});
  }
  r.note = "Reproduced: holds on every draw; contradicted: the Wilson interval lies wholly below "
           "1/2; undecided otherwise.";
  if (m["report"].contains("worst") && m["report"]["worst"].is_object())
    r.note += " Worst draw: replicate " +
              std::to_string(m["report"]["worst"].value("replicate", 0)) + ", failing " +
              std::to_string(m["report"]["worst"].value("claims_failing", 0)) +
              " claim(s); rerun it alone: " + m["report"]["worst"].value("rerun", std::string()) +
              ".";
  out.push_back(std::move(r));
}

// Rows: controller x joint; columns: the headline metrics.
void HeadlineTable(const json& m, std::vector<ResultTable>& out) {
  const json units = m.value("units", json::object());
  ResultTable r;
  r.id = "controllers_over_draws";
  r.title = "Each controller over the draws: mean [95 % interval] per joint";
  r.header = {"controller", "joint"};
  for (const auto& metric : ControllerHeadline()) {
    const std::string unit = units.value(metric, "");
    std::string words = metric.substr(metric.find('.') + 1);  // "settling_time" -> words
    for (char& c : words) c = c == '_' ? ' ' : c;
    r.header.push_back(words + (unit.empty() || unit == "1" ? "" : " [" + unit + "]"));
  }
  for (const auto& [name, run] : m["runs"].items()) {
    if (!run.contains("figures")) continue;
    for (int j = 0;; ++j) {
      const std::string jj = "[" + std::to_string(j) + "]";
      if (!run["figures"].contains(ControllerHeadline()[0] + jj)) break;
      std::vector<TableCell> row{Text(name), Text(std::to_string(j + 1))};
      for (const auto& metric : ControllerHeadline())
        row.push_back(IntervalAt(m, "runs." + name + ".figures['" + metric + jj + "']"));
      r.rows.push_back(row);
    }
  }
  r.note = "Student-t 95 % interval of the mean over the draws (each controller on the same "
           "draws); a joint that never settles in a draw is left out of that draw's mean.";
  if (!r.rows.empty()) out.push_back(std::move(r));
}

}  // namespace

void ControllerTables(const json& metrics, std::vector<ResultTable>& out) {
  const json report = metrics.value("report", json::object());
  const bool draws = report.contains("claims") && report["claims"].is_array() &&
                     !report["claims"].empty() && report["claims"][0].contains("wilson95");
  if (!draws) return;  // one run or variants: report.runs is the page's own table
  ClaimsTable(metrics, out);
  if (metrics.contains("runs") && metrics["runs"].is_object()) HeadlineTable(metrics, out);
}

}  // namespace armbench
