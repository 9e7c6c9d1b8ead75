// SPDX-License-Identifier: MIT
// Table 2 of one run beside its round-off spread (scenario section roundoff_check): each
// improvement and sliding-mode cell as value ± the largest deviation of a perturbed copy from
// it, and claims T1-T4 re-judged so that a joint counts only when every run agrees: a claim
// that one of the runs would turn is "undecided (inside the round-off spread)", not decided.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "core/number_text.h"
#include "studies/observer/observer_study.h"
#include "studies/roundoff_check.h"

namespace armbench {
using nlohmann::json;

namespace {

// For every run: does the item hold? All runs: kHolds; none: kFails; some: kFlips.
enum class Agreement { kHolds, kFails, kFlips };

Agreement Agree(const std::vector<bool>& holds) {
  const size_t n = std::count(holds.begin(), holds.end(), true);
  return n == holds.size() ? Agreement::kHolds : n == 0 ? Agreement::kFails : Agreement::kFlips;
}

// The runs' values of table2 path p at joint j (the unperturbed value alone when unknown).
std::vector<double> Runs(const json& check, const std::string& p, int j, double value) {
  std::vector<double> v;
  for (double x : RoundoffRuns(check, p + "[" + std::to_string(j) + "]"))
    if (std::isfinite(x)) v.push_back(x);  // a failed copy has no value
  if (v.empty()) v.push_back(value);
  return v;
}

std::string Deviation(const json& check, const std::string& p, int j, double value,
                      const char* fmt) {
  double dev = 0;
  for (double x : Runs(check, p, j, value))
    if (std::isfinite(x)) dev = std::max(dev, std::fabs(x - value));
  char b[48];
  std::snprintf(b, sizeof(b), "%.2g", dev);
  return ReadableNumber(fmt, value) + " ±" + b;
}

// The table: every linear, sliding-mode and improvement cell as value ± its spread.
std::string SpreadTable(json& t, const json& check, int n) {
  std::string s;
  char buf[160];
  std::snprintf(buf, sizeof(buf),
                "\nRound-off spread of Table 2: %d copies, same seed, initial angles offset by "
                "%.3g rad (seeded); value ± the largest deviation of a copy from it\n",
                check["runs"].get<int>(), check["size"].get<double>());
  s += buf;
  s += "                              ";
  for (int j = 0; j < n; ++j) {
    std::snprintf(buf, sizeof(buf), "joint %-12d", j + 1);
    s += buf;
  }
  s += "\n";
  for (const char* stat : {"max", "rms"}) {
    const std::string key = std::string(stat) + "_error";
    const std::string title = std::string(stat) == "max" ? "max error" : "RMS error";
    for (const auto& [label, field, fmt] :
         {std::tuple<std::string, std::string, const char*>{"linear", "linear", "%.4f"},
          {"sliding-mode", "sliding", "%.4f"},
          {"improvement %", "improvement_percent", "%.2f"}}) {
      std::snprintf(buf, sizeof(buf), "%-30s", (title + "  " + label).c_str());
      s += buf;
      for (int j = 0; j < n; ++j) {
        const std::string cell =
            Deviation(check, "table2." + key + "." + field, j, t[key][field][j], fmt);
        std::snprintf(buf, sizeof(buf), "%-18s", cell.c_str());
        s += buf;
      }
      s += "\n";
    }
  }
  return s;
}

// Re-judges claim `id` of t["claims"] per item: whether it holds in every run, none, or some
// (`holds(i)`: per run). Returns its line of the report.
std::string JudgeWithSpread(json& t, const json& check, const std::string& id, int items,
                            const std::function<std::vector<bool>(int)>& holds, bool all_needed) {
  json held = json::array(), failed = json::array(), flips = json::array();
  for (int i = 0; i < items; ++i) {
    const Agreement a = Agree(holds(i));
    (a == Agreement::kHolds ? held : a == Agreement::kFails ? failed : flips).push_back(i + 1);
  }
  std::string verdict;
  if (all_needed)  // the claim holds when every item does
    verdict = !failed.empty() ? "not reproduced"
              : flips.empty() ? "reproduced"
                              : "undecided (inside the round-off spread)";
  for (auto& c : t["claims"]) {
    if (c["id"] != id) continue;
    c["verdict_unperturbed"] = c["verdict"];
    c["verdict"] = verdict;
    c["roundoff"] = {{"holds_in_every_run", held},
                     {"fails_in_every_run", failed},
                     {"turns_between_runs", flips},
                     {"runs", check["runs"].get<int>() + 1}};
  }
  char buf[160];
  std::snprintf(buf, sizeof(buf),
                "  %s [%s]: holds in every run on %zu, fails in every run on %zu, ", id.c_str(),
                verdict.c_str(), held.size(), failed.size());
  return buf + ("turns between runs on " + std::to_string(flips.size()) +
                (flips.empty() ? "" : " (" + flips.dump() + ")") + "\n");
}

}  // namespace

std::string Table2RoundoffReport(json& t, const json& check) {
  const int n = static_cast<int>(t["max_error"]["linear"].size());
  std::string s = SpreadTable(t, check, n);
  // Claims: per item, whether it holds in every run, none, or some.
  s += "Claims with the round-off spread (an item counts only when all " +
       std::to_string(check["runs"].get<int>() + 1) +
       " runs agree; items are joints, T3's are joint x max/RMS):\n";
  for (const char* stat : {"max", "rms"}) {
    const std::string key = std::string(stat) + "_error";
    s += JudgeWithSpread(
        t, check, std::string(stat) == "max" ? "T1" : "T2", n,
        [&](int j) {
          std::vector<bool> h;
          for (double v : Runs(check, "table2." + key + ".improvement_percent", j,
                               t[key]["improvement_percent"][j]))
            h.push_back(v > 0);  // (linear - sliding) / linear > 0: sliding below linear
          return h;
        },
        true);
  }
  if (t.contains("paper")) {
    s += JudgeWithSpread(
        t, check, "T3", 2 * n,
        [&](int i) {
          const std::string key = i < n ? "max_error" : "rms_error";
          const int j = i % n;
          const double paper = t["paper"][key]["improvement_percent_from_rows"][j];
          std::vector<bool> h;
          for (double v : Runs(check, "table2." + key + ".improvement_percent", j,
                               t[key]["improvement_percent"][j]))
            h.push_back(std::fabs(v - paper) <= 10);
          return h;
        },
        true);
  }
  s += JudgeWithSpread(
      t, check, "T4", n,
      [&](int j) {
        const std::vector<double> a = Runs(check, "table2.velocity.stsmo_roughness", j,
                                           t["velocity"]["stsmo_roughness"][j]),
                                  b = Runs(check, "table2.velocity.finite_difference_roughness", j,
                                           t["velocity"]["finite_difference_roughness"][j]);
        std::vector<bool> h;
        for (size_t k = 0; k < std::min(a.size(), b.size()); ++k) h.push_back(a[k] < b[k]);
        return h;
      },
      true);
  return s;
}

}  // namespace armbench
