#include "studies/observer/calibration/held_out_table.h"

#include <cstdio>
#include <vector>

#include "runner/parallel_for.h"
#include "stats/summary.h"
#include "studies/observer/calibration/probe.h"
#include "studies/observer/paper_values.h"

namespace armbench::calibration {
using nlohmann::json;

std::string HeldOutTable2(const Scenario& base, const HeldOutSpec& spec, json& table) {
  std::vector<json> metrics(spec.seeds);
  ParallelFor(metrics.size(), spec.jobs, [&](size_t k) {
    metrics[k] = ProbeMetrics(ProbeScenario(base, spec.parameter, spec.value, spec.first_seed + k));
  });
  const std::string ids[2] = {base.pair_baseline, base.pair_proposed};
  const char* roles[2] = {"baseline (fitted)", "held out (never fitted)"};
  table = json::object();
  table["parameter"] = spec.parameter;
  table["value"] = spec.value;
  table["seeds"] = spec.seeds;
  table["first_seed"] = spec.first_seed;
  table["rule"] =
      "per cell: mean over seeds; prediction95 = mean +- t(0.975, n-1) sd sqrt(1 + 1/n), where "
      "one more seed's figure falls; inside = the paper's value lies in prediction95; ratio = "
      "mean / paper";
  std::string text;
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "Table 2 at %s = %.4g over %d seeds (%llu..%llu): mean [per-seed 95%% prediction "
                "interval] paper, ratio ours/paper, paper inside?\n",
                spec.parameter.c_str(), spec.value, spec.seeds,
                static_cast<unsigned long long>(spec.first_seed),
                static_cast<unsigned long long>(spec.first_seed + spec.seeds - 1));
  text += buf;
  int inside_count[2] = {0, 0}, cells = 0;
  for (const char* stat : {"max", "rms"}) {
    const bool is_max = std::string(stat) == "max";
    const double* paper_rows[2] = {is_max ? paper::kMaxLinear : paper::kRmsLinear,
                                   is_max ? paper::kMaxSliding : paper::kRmsSliding};
    text += std::string("\n") + (is_max ? "max error" : "RMS error") + " [N m]\n";
    for (int o = 0; o < 2; ++o) {
      std::snprintf(buf, sizeof(buf), "  %s '%s'\n", roles[o], ids[o].c_str());
      text += buf;
      json rows = json::array();
      for (int j = 0; j < base.n; ++j) {
        std::vector<double> x;
        for (const json& m : metrics)
          x.push_back(m["observers"][ids[o]][std::string("tau_error_") + stat][j].get<double>());
        const stats::Interval pi = stats::PredictionInterval(x);
        const double paper_value = paper_rows[o][j];
        const bool inside = pi.defined && paper_value >= pi.low && paper_value <= pi.high;
        inside_count[o] += inside;
        cells += o == 0;
        rows.push_back({{"joint", j + 1},
                        {"mean", pi.estimate},
                        {"prediction95", pi.defined ? json{pi.low, pi.high} : json(nullptr)},
                        {"paper", paper_value},
                        {"ratio", pi.estimate / paper_value},
                        {"paper_inside", inside}});
        std::snprintf(buf, sizeof(buf),
                      "    joint %d  %8.3f [%8.3f, %8.3f]  paper %8.4f  ratio %5.2f  %s\n", j + 1,
                      pi.estimate, pi.low, pi.high, paper_value, pi.estimate / paper_value,
                      inside ? "inside" : "outside");
        text += buf;
      }
      table[std::string(stat) + "_error"][ids[o]] = rows;
    }
  }
  table["paper_inside_count"] = {
      {ids[0], inside_count[0]}, {ids[1], inside_count[1]}, {"of", cells}};
  std::snprintf(buf, sizeof(buf),
                "\npaper's value inside the per-seed 95%% prediction interval: baseline %d of %d "
                "cells, held-out %d of %d cells\n",
                inside_count[0], cells, inside_count[1], cells);
  text += buf;
  return text;
}

}  // namespace armbench::calibration
