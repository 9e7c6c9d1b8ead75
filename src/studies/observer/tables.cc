// SPDX-License-Identifier: MIT
// Table 2 as a paper prints it, from metrics.json: one row per joint, the observers' torque
// estimation errors in N m, the paper's value under ours where the paper has one.
#include <string>

#include "studies/observer/observer_study.h"

namespace armbench {
using figures::IntervalAt;
using figures::NumberAt;
using figures::ResultTable;
using figures::TableCell;
using figures::Text;
using figures::WithPaper;
using nlohmann::json;

namespace {

// "stsmo_rms_error" -> "stsmo RMS error".
std::string Heading(std::string key) {
  for (char& c : key)
    if (c == '_') c = ' ';
  const size_t rms = key.find("rms");
  if (rms != std::string::npos) key.replace(rms, 3, "RMS");
  return key;
}

const char* StatName(const std::string& stat) { return stat == "max_error" ? "maximum" : "RMS"; }

// The observer ids of a table block: the paper's pair (baseline, proposed), then the others.
std::vector<std::string> BlockObserverIds(const json& block, const std::string& baseline,
                                          const std::string& proposed) {
  std::vector<std::string> ids{baseline, proposed};
  for (const auto& [k, v] : block.items())
    if (v.is_array() && k != baseline && k != proposed && k != "improvement_percent" &&
        k != "verdict")
      ids.push_back(k);
  return ids;
}

// Over replicates: joint | each observer | each paired difference | improvement | verdict.
void EnsembleTable(const json& m, const std::string& stat, std::vector<ResultTable>& out) {
  const json& t = m["table2_ensemble"];
  if (!t.contains(stat) || !t[stat].is_object()) return;
  const std::string base = t.value("baseline", "linear"), prop = t.value("proposed", "stsmo");
  const std::string p = "table2_ensemble." + stat;
  const std::vector<std::string> ids = BlockObserverIds(t[stat], base, prop);
  const int reps = t.value("replicates", 0);
  ResultTable r;
  r.id = "table2_" + stat;
  r.title = std::string("Table 2, ") + StatName(stat) + " torque estimation error over " +
            std::to_string(reps) + " replicates (mean [95 % interval]" +
            (t.contains("paper") ? "; paper below)" : ")");
  r.header.push_back("joint");
  for (const auto& id : ids) r.header.push_back(id + " [N m]");
  std::vector<std::string> others;
  for (const auto& id : ids)
    if (id != base && t[stat].contains("difference") && t[stat]["difference"].contains(id))
      others.push_back(id);
  for (const auto& id : others) r.header.push_back(id + " - " + base + " [N m]");
  r.header.push_back("improvement [%]");
  r.header.push_back("verdict (" + prop + " below " + base + ")");
  const size_t n = t[stat][base].size();
  for (size_t j = 0; j < n; ++j) {
    const std::string jj = "[" + std::to_string(j) + "]";
    std::vector<TableCell> row{Text(std::to_string(j + 1))};
    for (const auto& id : ids) {
      const TableCell c = IntervalAt(m, p + "." + id + jj);
      const char* role = id == base ? "baseline" : id == prop ? "proposed" : nullptr;
      row.push_back(role ? WithPaper(c, m, "table2_ensemble.paper." + stat + "." + role + jj) : c);
    }
    for (const auto& id : others) row.push_back(IntervalAt(m, p + ".difference." + id + jj));
    row.push_back(WithPaper(IntervalAt(m, p + ".improvement_percent" + jj), m,
                            "table2_ensemble.paper." + stat + ".improvement_percent" + jj));
    const json verdicts = t[stat].value("verdict", json::array());
    TableCell v =
        Text(j < verdicts.size() && verdicts[j].is_string() ? verdicts[j].get<std::string>() : "-");
    v.verdict = v.text;
    row.push_back(v);
    r.rows.push_back(row);
  }
  r.note = "Mean over the replicates with its 95 % Student-t interval [low, high]; '" + prop +
           " - " + base + "' is the paired difference on the same replicate; improvement = (" +
           base + " - " + prop + ") / " + base +
           " per replicate. The verdict: reproduced when the difference's interval lies wholly "
           "below 0, contradicted when wholly above, undecided otherwise.";
  out.push_back(std::move(r));
}

void VelocityTable(const json& m, std::vector<ResultTable>& out) {
  const json& t = m["table2_ensemble"];
  if (!t.contains("velocity_roughness_difference")) return;
  ResultTable r;
  r.id = "table2_velocity";
  r.title = "Velocity estimate roughness, STSMO - finite difference, over " +
            std::to_string(t.value("replicates", 0)) + " replicates (claim T4)";
  r.header = {"joint", "roughness difference [rad/s]"};
  for (size_t j = 0; j < t["velocity_roughness_difference"].size(); ++j)
    r.rows.push_back({Text(std::to_string(j + 1)),
                      IntervalAt(m, "table2_ensemble.velocity_roughness_difference[" +
                                        std::to_string(j) + "]")});
  r.note =
      "Paired difference of the RMS sample-to-sample change of the velocity estimate, mean "
      "[95 % interval]; below 0: the STSMO is smoother, as the paper's Fig. 4 shows.";
  out.push_back(std::move(r));
}

// One run: joint | per statistic, each observer ours (paper) and the improvement.
void SingleRunTable(const json& m, const std::string& at, const std::string& run,
                    std::vector<ResultTable>& out) {
  const json& t = *figures::JsonAt(m, at);
  ResultTable r;
  r.id = run.empty() ? "table2" : "table2_" + run;
  const bool paper = t.contains("paper");
  r.title = "Table 2, torque estimation error of " + (run.empty() ? "one run" : "run " + run) +
            " (one seed: a point estimate" + (paper ? "; paper below)" : ")");
  r.header.push_back("joint");
  const std::string lin = t.value("linear", "linear"), sl = t.value("sliding", "stsmo");
  std::vector<std::string> others;
  const json extra = t.value("others", json::object());
  for (const auto& [id, v] : extra.items()) others.push_back(id);
  for (const char* stat : {"max_error", "rms_error"}) {
    const std::string s = stat == std::string("max_error") ? "max" : "RMS";
    r.header.push_back(s + " " + lin + " [N m]");
    r.header.push_back(s + " " + sl + " [N m]");
    for (const auto& id : others) r.header.push_back(s + " " + id + " [N m]");
    r.header.push_back(s + " improvement [%]");
  }
  const size_t n = t.value("max_error", json::object()).value("linear", json::array()).size();
  // With a round-off check (metrics.json roundoff_check.figures, keyed by the cell's path),
  // each cell also carries the largest deviation of a perturbed copy, as report.txt prints it.
  const json* roundoff = figures::JsonAt(m, "roundoff_check.figures");
  const json deviations = roundoff ? *roundoff : json::object();
  auto cell = [&](const std::string& path) {
    return figures::WithDeviation(NumberAt(m, path), deviations);
  };
  for (size_t j = 0; j < n; ++j) {
    const std::string jj = "[" + std::to_string(j) + "]";
    std::vector<TableCell> row{Text(std::to_string(j + 1))};
    for (const char* stat : {"max_error", "rms_error"}) {
      const std::string p = at + "." + stat, pp = at + ".paper." + stat;
      row.push_back(WithPaper(cell(p + ".linear" + jj), m, pp + ".linear" + jj));
      row.push_back(WithPaper(cell(p + ".sliding" + jj), m, pp + ".sliding" + jj));
      for (const auto& id : others) row.push_back(cell(at + ".others." + id + "." + stat + jj));
      row.push_back(WithPaper(cell(p + ".improvement_percent" + jj), m,
                              pp + ".improvement_percent_from_rows" + jj));
    }
    r.rows.push_back(row);
  }
  r.note = std::string(
               "One seed: every cell is a point estimate (run with --seeds N for "
               "intervals).") +
           (paper ? " The paper's improvement is computed from its rows."
                  : " Not the paper's setup: no paper values.") +
           (roundoff ? " ± is the largest deviation of a round-off copy (same seed, initial "
                       "angles offset by a seeded tiny amount; roundoff_check in metrics.json), "
                       "a lower bound on round-off sensitivity."
                     : "");
  out.push_back(std::move(r));
}

// One run: the velocity estimates behind claim T4 (the paper's Fig. 4 has no table of them).
void SingleRunVelocityTable(const json& m, const std::string& at, const std::string& run,
                            std::vector<ResultTable>& out) {
  const json* v = figures::JsonAt(m, at + ".velocity");
  if (!v || !v->is_object()) return;
  const std::string sl = figures::JsonAt(m, at)->value("sliding", "stsmo");
  ResultTable r;
  r.id = run.empty() ? "table2_velocity" : "table2_velocity_" + run;
  r.title = "Velocity estimate of " + (run.empty() ? "one run" : "run " + run) + ", " + sl +
            " vs finite difference (claim T4; one seed: a point estimate)";
  r.header = {"joint"};
  std::vector<std::string> keys;
  for (const auto& [k, a] : v->items())
    if (a.is_array()) {
      keys.push_back(k);
      r.header.push_back(Heading(k) + " [rad/s]");
    }
  const size_t n = keys.empty() ? 0 : (*v)[keys[0]].size();
  for (size_t j = 0; j < n; ++j) {
    std::vector<TableCell> row{Text(std::to_string(j + 1))};
    for (const auto& k : keys)
      row.push_back(NumberAt(m, at + ".velocity." + k + "[" + std::to_string(j) + "]"));
    r.rows.push_back(row);
  }
  r.note =
      "RMS error of the velocity estimate against the true velocity, and its roughness (RMS "
      "sample-to-sample change); T4 holds where the estimate is smoother than the finite "
      "difference.";
  out.push_back(std::move(r));
}

}  // namespace

void ObserverTables(const json& metrics, std::vector<ResultTable>& out) {
  if (metrics.contains("table2_ensemble") && metrics["table2_ensemble"].is_object()) {
    EnsembleTable(metrics, "max_error", out);
    EnsembleTable(metrics, "rms_error", out);
    VelocityTable(metrics, out);
  } else if (metrics.contains("table2") && metrics["table2"].is_object()) {
    SingleRunTable(metrics, "table2", "", out);
    SingleRunVelocityTable(metrics, "table2", "", out);
  } else if (metrics.contains("runs") && metrics["runs"].is_object()) {
    // Variants: each run's Table 2 (a run's name is a Names-checked word: a plain path key).
    for (const auto& [run, r] : metrics["runs"].items())
      if (r.is_object() && r.contains("table2") && r["table2"].is_object() &&
          !r.contains("table2_ensemble")) {
        SingleRunTable(metrics, "runs." + run + ".table2", run, out);
        SingleRunVelocityTable(metrics, "runs." + run + ".table2", run, out);
      }
  }
}

}  // namespace armbench
