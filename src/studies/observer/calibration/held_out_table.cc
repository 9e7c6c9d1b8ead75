// SPDX-License-Identifier: MIT
#include "studies/observer/calibration/held_out_table.h"

#include <cstdio>
#include <vector>

#include "runner/parallel_for.h"
#include "stats/summary.h"
#include "studies/observer/calibration/probe.h"
#include "studies/observer/observer_pair.h"
#include "studies/observer/paper_values.h"

namespace armbench::calibration {
using nlohmann::json;

namespace {

// The cells of one observer's row of statistic `stat`, joint by joint, against the paper.
struct RowCells {
  json rows = json::array();
  int inside_count = 0;
  std::string text;
};

RowCells PaperCells(const std::vector<json>& metrics, const std::string& id, const char* stat,
                    const double* paper_row, int n) {
  RowCells c;
  char buf[512];
  for (int j = 0; j < n; ++j) {
    std::vector<double> x;
    for (const json& m : metrics)
      x.push_back(m["observers"][id][std::string("tau_error_") + stat][j].get<double>());
    const stats::Interval pi = stats::PredictionInterval(x);
    const double paper_value = paper_row[j];
    const bool inside = pi.defined && paper_value >= pi.low && paper_value <= pi.high;
    c.inside_count += inside;
    c.rows.push_back({{"joint", j + 1},
                      {"mean", pi.estimate},
                      {"prediction95", pi.defined ? json{pi.low, pi.high} : json(nullptr)},
                      {"paper", paper_value},
                      {"ratio", pi.estimate / paper_value},
                      {"paper_inside", inside}});
    std::snprintf(buf, sizeof(buf),
                  "    joint %d  %8.3f [%8.3f, %8.3f]  paper %8.4f  ratio %5.2f  %s\n", j + 1,
                  pi.estimate, pi.low, pi.high, paper_value, pi.estimate / paper_value,
                  inside ? "inside" : "outside");
    c.text += buf;
  }
  return c;
}

// The settings, what was fitted and the rule (the table's fields before its cells).
void DescribeHeldOut(const HeldOutSpec& spec, json& table) {
  table = json::object();
  json settings = json::object();
  for (const Setting& st : spec.settings) settings[st.path] = st.value;
  table["settings"] = settings;
  if (spec.settings.size() == 1 && spec.settings[0].value.is_number()) {
    table["parameter"] = spec.settings[0].path;
    table["value"] = spec.settings[0].value;
  }
  table["fitted"] = {{"statistic", spec.fitted_statistic}, {"how", spec.fitted_how}};
  table["seeds"] = spec.seeds;
  table["first_seed"] = spec.first_seed;
  table["rule"] =
      "per cell: mean over seeds; prediction95 = mean +- t(0.975, n-1) sd sqrt(1 + 1/n), where "
      "one more seed's figure falls; inside = the paper's value lies in prediction95; ratio = "
      "mean / paper; held out = every row but the fitted statistic's";
}

}  // namespace

std::string HeldOutTable2(const Scenario& base, const HeldOutSpec& spec, json& table) {
  std::vector<json> metrics(spec.seeds);
  ParallelFor(metrics.size(), spec.jobs, [&](size_t k) {
    metrics[k] = ProbeMetrics(ProbeScenario(base, spec.settings, spec.first_seed + k));
  });
  const std::string ids[2] = {SectionOf<ObserverPair>(base).baseline,
                              SectionOf<ObserverPair>(base).proposed};
  const char* roles[2] = {"baseline", "proposed"};
  DescribeHeldOut(spec, table);
  std::string text;
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "Table 2 at %s over %d seeds (%llu..%llu): mean [per-seed 95%% prediction "
                "interval] paper, ratio ours/paper, paper inside?\n",
                SettingsText(spec.settings).c_str(), spec.seeds,
                static_cast<unsigned long long>(spec.first_seed),
                static_cast<unsigned long long>(spec.first_seed + spec.seeds - 1));
  text += buf;
  int held_out_inside = 0, held_out_cells = 0;
  json counts = json::array();
  std::string summary;
  for (const char* stat : {"max", "rms"}) {
    const bool is_max = std::string(stat) == "max";
    const double* paper_rows[2] = {is_max ? paper::kMaxLinear : paper::kRmsLinear,
                                   is_max ? paper::kMaxSliding : paper::kRmsSliding};
    text += std::string("\n") + (is_max ? "max error" : "RMS error") + " [N m]\n";
    for (int o = 0; o < 2; ++o) {
      const std::string figure = "observers." + ids[o] + ".tau_error_" + stat;
      const bool fitted = figure == spec.fitted_statistic;
      const std::string role =
          std::string(roles[o]) + (fitted ? " (fitted: " + spec.fitted_how + ")" : " (held out)");
      std::snprintf(buf, sizeof(buf), "  %s '%s'\n", role.c_str(), ids[o].c_str());
      text += buf;
      const RowCells c = PaperCells(metrics, ids[o], stat, paper_rows[o], base.n);
      text += c.text;
      table[std::string(stat) + "_error"][ids[o]] = c.rows;
      counts.push_back({{"observer", ids[o]},
                        {"statistic", stat},
                        {"held_out", !fitted},
                        {"paper_inside", c.inside_count},
                        {"of", base.n}});
      if (!fitted) {
        held_out_inside += c.inside_count;
        held_out_cells += base.n;
      }
      std::snprintf(buf, sizeof(buf), "%s%s %s %s %d of %d", summary.empty() ? "" : "; ",
                    ids[o].c_str(), stat, fitted ? "(fitted)" : "(held out)", c.inside_count,
                    base.n);
      summary += buf;
    }
  }
  table["paper_inside"] = counts;
  table["paper_inside_held_out"] = {{"inside", held_out_inside}, {"of", held_out_cells}};
  text +=
      "\npaper's value inside the per-seed 95% prediction interval: " + summary +
      "\nheld-out cells (what the calibration is judged by): " + std::to_string(held_out_inside) +
      " of " + std::to_string(held_out_cells) + "\n";
  return text;
}

}  // namespace armbench::calibration
