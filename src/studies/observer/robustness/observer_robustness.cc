// SPDX-License-Identifier: MIT
#include "studies/observer/robustness/observer_robustness.h"

#include <cstdio>
#include <map>
#include <vector>

#include "core/error.h"
#include "runner/batch.h"
#include "runner/ensemble.h"
#include "runner/metrics.h"
#include "runner/parallel_for.h"
#include "runner/runner.h"
#include "stats/verdict.h"
#include "studies/interval_json.h"
#include "studies/observer/observer_pair.h"
#include "studies/observer/observer_study.h"

namespace armbench::robustness {
using nlohmann::json;

namespace {

struct ObserverChoice {
  double from;
  int lag;
  double exclude;  // [s]; 0 = off
};

// The committed study's choice is the first: from 0.5 s, lag 1, nothing excluded.
std::vector<ObserverChoice> Choices() {
  std::vector<ObserverChoice> c;
  for (double from : {0.5, 2.0})
    for (int lag : {1, 0, 2})
      for (double exclude : {0.0, 0.05}) c.push_back({from, lag, exclude});
  return c;
}

std::string ObserverLabel(const ObserverChoice& c) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "from=%gs lag=%d exclude=%s", c.from, c.lag,
                c.exclude > 0 ? "50ms" : "off");
  return buf;
}

void Apply(const ObserverChoice& c, Scenario& s) {
  s.metrics_from = c.from;
  s.torque_lag = c.lag;
  s.exclude_after_torque_steps = c.exclude;
}

Scenario SingleRun(const Scenario& base, std::uint64_t seed) {
  json doc = base.raw;
  doc.erase("ensemble");
  doc["seed"] = seed;
  return ParseScenario(doc, base.file, base.studies);
}

// Per-item verdicts of one choice's ledger: "T1 joint 3" -> "reproduced", and each claim's
// overall verdict ("T1" -> ...).
std::vector<std::pair<std::string, std::string>> Items(const json& table, int n) {
  std::vector<std::pair<std::string, std::string>> items;
  for (const json& c : table["claims"]) items.emplace_back(c["id"], c["verdict"]);
  for (int j = 0; j < n; ++j) {
    items.emplace_back("T1 joint " + std::to_string(j + 1), table["max_error"]["verdict"][j]);
    items.emplace_back("T2 joint " + std::to_string(j + 1), table["rms_error"]["verdict"][j]);
    const stats::Interval i = IntervalFromCell(table["velocity_roughness_difference"][j]);
    items.emplace_back("T4 joint " + std::to_string(j + 1),
                       stats::VerdictName(stats::BelowBoundary(i)));
  }
  return items;
}

// Each item's verdict under every choice, items in first-seen order.
struct ItemVerdicts {
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::string>> by_item;
};

// The ensemble Table 2 of every choice; returns each choice's entry of the result.
json VerdictsPerChoice(const Scenario& base, const Scenario& probe,
                       const std::vector<ObserverChoice>& choices,
                       const std::vector<std::vector<json>>& metrics, ItemVerdicts& v) {
  json per_choice = json::array();
  for (size_t c = 0; c < choices.size(); ++c) {
    EnsembleRun er;
    er.scenario = probe;
    Apply(choices[c], er.scenario);
    er.metrics = metrics[c];
    json table;
    ObserverTable2Ensemble(er, table);
    if (table.is_null())
      throw InputError(base.file + ": pair: robustness needs the observers pair.baseline '" +
                       SectionOf<ObserverPair>(base).baseline + "' and pair.proposed '" +
                       SectionOf<ObserverPair>(base).proposed + "'");
    json verdicts = json::object();
    for (const auto& [item, verdict] : Items(table, probe.n)) {
      if (!v.by_item.count(item)) v.order.push_back(item);
      v.by_item[item].push_back(verdict);
      verdicts[item] = verdict;
    }
    per_choice.push_back({{"metrics_from", choices[c].from},
                          {"torque_lag", choices[c].lag},
                          {"exclude_after_torque_steps", choices[c].exclude},
                          {"label", ObserverLabel(choices[c])},
                          {"verdicts", verdicts}});
  }
  return per_choice;
}

// One item over the choices: its counts, whether it survives, where it changes; its line of
// the text report goes to `text`.
json ItemSurvival(const std::string& item, const std::vector<std::string>& v,
                  const std::vector<ObserverChoice>& choices, std::string& text, int& survived) {
  int r = 0, u = 0, x = 0;
  for (const std::string& s : v) (s == "reproduced" ? r : s == "undecided" ? u : x) += 1;
  const bool survives = (r == static_cast<int>(v.size()) || u == static_cast<int>(v.size()) ||
                         x == static_cast<int>(v.size()));
  survived += survives;
  std::string where;  // the choices that change the committed verdict
  for (size_t c = 0; c < v.size(); ++c)
    if (v[c] != v[0])
      where += (where.empty() ? "" : "; ") + ObserverLabel(choices[c]) + ": " + v[c];
  char buf[512];
  std::snprintf(buf, sizeof(buf), "%-18s %-14s %2d/%2d/%-18d %s\n", item.c_str(), v[0].c_str(), r,
                u, x, survives ? ("yes (" + v[0] + ")").c_str() : "no");
  text += buf;
  return {{"item", item},
          {"committed", v[0]},
          {"counts", {{"reproduced", r}, {"undecided", u}, {"contradicted", x}}},
          {"survives", survives},
          {"changed_under", where}};
}

std::string RobustnessHead(const RobustnessSpec& spec, size_t choices) {
  std::string text;
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "Robustness of the observer verdicts over %d replicates (seeds %llu..%llu) to %zu "
                "scoring choices:\nwindow start {0.5, 2} s x torque scoring lag {1, 0, 2} steps x "
                "50 ms after each friction torque step {scored, excluded}\n(committed choice: "
                "from 0.5 s, lag 1, scored). Verdict counts over the %zu choices.\n\n",
                spec.seeds, static_cast<unsigned long long>(spec.first_seed),
                static_cast<unsigned long long>(spec.first_seed + spec.seeds - 1), choices,
                choices);
  text += buf;
  std::snprintf(buf, sizeof(buf), "%-18s %-14s %-24s %s\n", "item", "committed",
                "r/u/c over choices", "survives every choice");
  return text + buf;
}

}  // namespace

void CheckRobustnessScenario(const Scenario& base) {
  if (!base.variants.is_null() || !base.sweep.is_null())
    throw InputError(base.file + ": robustness needs a single run (no variants or sweep)");
  auto has = [&base](const std::string& id) {
    for (const auto& o : base.observers)
      if (o.id == id) return true;
    return false;
  };
  if (!has(SectionOf<ObserverPair>(base).baseline) || !has(SectionOf<ObserverPair>(base).proposed))
    throw InputError(base.file + ": pair: robustness needs the observers pair.baseline '" +
                     SectionOf<ObserverPair>(base).baseline + "' and pair.proposed '" +
                     SectionOf<ObserverPair>(base).proposed + "'");
}

std::string ObserverRobustness(const Scenario& base, const RobustnessSpec& spec, json& result) {
  CheckRobustnessScenario(base);
  const std::vector<ObserverChoice> choices = Choices();
  // metrics[choice][replicate]
  std::vector<std::vector<json>> metrics(choices.size(), std::vector<json>(spec.seeds));
  const Scenario probe = SingleRun(base, spec.first_seed);  // validates before any run
  ParallelFor(static_cast<size_t>(spec.seeds), spec.jobs, [&](size_t k) {
    PreparedRun run = PrepareRun(SingleRun(base, spec.first_seed + k));
    const RunOutput o = ExecuteRun(run);
    for (size_t c = 0; c < choices.size(); ++c) {
      Apply(choices[c], run.scenario);  // scoring only: the record is the same run
      json m = ComputeMetrics(run, o.record);
      RunAnalysis table2;  // the observer study's Table 2 of this choice (studies/observer/)
      AnalyzeTable2Run(MakeRunView(run, 0, "", false, o.record, m), table2);
      MergeInto(m, table2.metrics);
      metrics[c][k] = std::move(m);
    }
  });

  result = {{"replicates", spec.seeds},
            {"first_seed", spec.first_seed},
            {"rule",
             "each choice scored on the same replicates; per choice the ensemble's three-valued "
             "verdicts (95% CI of the paired difference); an item survives when its verdict is "
             "the same under every choice"}};
  ItemVerdicts v;
  result["choices"] = VerdictsPerChoice(base, probe, choices, metrics, v);

  std::string text = RobustnessHead(spec, choices.size());
  json items = json::array();
  int survived = 0;
  for (const std::string& item : v.order)
    items.push_back(ItemSurvival(item, v.by_item[item], choices, text, survived));
  result["items"] = items;
  result["surviving"] = survived;
  char buf[512];
  std::snprintf(buf, sizeof(buf), "\n%d of %zu verdicts survive every choice.\n", survived,
                v.order.size());
  text += buf;
  return text;
}

StudyProcedure ObserverRobustnessCommand(const Scenario& s, const RobustnessRequest& r) {
  CheckRobustnessScenario(s);
  RobustnessSpec spec;
  spec.seeds = r.seeds > 0 ? r.seeds : 32;
  spec.first_seed = s.first_seed;
  spec.jobs = r.jobs;
  return [s, spec, quiet = r.quiet](json& result) {
    if (!quiet)
      std::fprintf(stderr, "armbench: robustness: %d replicates x 12 scoring choices...\n",
                   spec.seeds);
    return StudyCommandResult{ObserverRobustness(s, spec, result)};
  };
}

}  // namespace armbench::robustness
