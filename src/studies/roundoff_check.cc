// SPDX-License-Identifier: MIT
#include "studies/roundoff_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "runner/parallel_for.h"
#include "runner/progress.h"
#include "studies/ensemble_summary.h"

namespace armbench {
using nlohmann::json;

void RoundoffCheckConfig::Check(const SectionContext& c) const {
  if (size > kMaxInitialPerturbation)
    throw InputError(c.file, "roundoff_check.size",
                     "expected a number > 0 and <= 1e-06 (a round-off-sized offset [rad]), got " +
                         json(size).dump());
  const Scenario& s = c.scenario;
  if (runs > 0 && (s.ensemble || !s.variants.is_null() || !s.sweep.is_null()))
    throw InputError(c.file, "roundoff_check.runs",
                     "expected 0 here: the round-off check repeats a single run; an ensemble, "
                     "variants or a sweep gets its spread from initial.perturbation instead");
}

StudySection RoundoffCheckSection() { return DeclareStudySection<RoundoffCheckConfig>(); }

Scenario RoundoffCopyScenario(const Scenario& s, int draw) {
  Scenario c = s;
  c.initial_perturbation = SectionOf<RoundoffCheckConfig>(s).size;
  c.perturbation_draw = draw;
  MutableSectionOf<RoundoffCheckConfig>(c).runs = 0;
  return c;
}

json RunRoundoffCheck(const Scenario& s, const BatchOptions& opt, const json& metrics) {
  const int K = SectionOf<RoundoffCheckConfig>(s).runs;
  ARMBENCH_DEMAND(K > 0);
  std::vector<json> copies(static_cast<size_t>(K), nullptr);
  std::vector<std::string> failures(static_cast<size_t>(K));
  Progress progress(s.name + " round-off check", static_cast<size_t>(K), !opt.quiet);
  ParallelFor(static_cast<size_t>(K), opt.jobs, [&](size_t k) {
    PreparedRun run = PrepareRun(RoundoffCopyScenario(s, static_cast<int>(k) + 1));
    try {  // metrics only: no files, no series
      copies[k] = ExecuteAndAnalyze(run, opt.post_run, 0, "", false, false).metrics;
    } catch (const RunFailed& e) {
      failures[k] = e.what();
    }
    progress.Done();
  });
  progress.Finish();
  // Row 0 the unperturbed run, rows 1..K the copies (null where one failed).
  std::vector<json> all{metrics};
  all.insert(all.end(), copies.begin(), copies.end());
  const FigureTable table = CollectFigures(all);
  json figures = json::object();
  for (const auto& [path, vals] : table) {
    if (!std::isfinite(vals[0])) continue;
    double lo = vals[0], hi = vals[0];
    for (double v : vals)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    json runs = json::array();  // [unperturbed, copy 1 .. K], null where missing
    for (double v : vals) runs.push_back(std::isfinite(v) ? json(v) : json(nullptr));
    figures[path] = {
        {"value", vals[0]}, {"min", lo}, {"max", hi}, {"spread", hi - lo}, {"runs", runs}};
  }
  json failed = json::array();
  for (int k = 0; k < K; ++k)
    if (!failures[k].empty())
      failed.push_back({{"perturbation_draw", k + 1}, {"failure", failures[k]}});
  return {{"runs", K},
          {"size", SectionOf<RoundoffCheckConfig>(s).size},
          {"rule",
           "same seed; copy i adds initial.perturbation = size (rad, std per joint) with "
           "perturbation_draw i; min/max over the unperturbed run and every copy, spread = max - "
           "min"},
          {"failed", failed},
          {"figures", figures}};
}

double RoundoffSpread(const json& check, const std::string& path) {
  const json& f = check["figures"];
  return f.contains(path) ? f[path]["spread"].get<double>() : 0.0;
}

std::pair<double, double> RoundoffRange(const json& check, const std::string& path, double value) {
  const json& f = check["figures"];
  if (!f.contains(path)) return {value, value};
  return {f[path]["min"].get<double>(), f[path]["max"].get<double>()};
}

std::vector<double> RoundoffRuns(const json& check, const std::string& path) {
  std::vector<double> v;
  const json& f = check["figures"];
  if (f.contains(path))
    for (const auto& x : f[path]["runs"]) v.push_back(x.is_number() ? x.get<double>() : NAN);
  return v;
}

std::string FormatRoundoffCheck(const json& check) {
  const json& f = check["figures"];
  std::vector<std::pair<double, std::string>> moved;  // relative spread, path
  for (auto it = f.begin(); it != f.end(); ++it) {
    const double spread = it.value()["spread"], v = it.value()["value"];
    if (spread > 0) moved.push_back({spread / std::max(std::fabs(v), 1e-300), it.key()});
  }
  std::sort(moved.begin(), moved.end(), [](const auto& a, const auto& b) { return a > b; });
  char buf[320];
  std::snprintf(buf, sizeof(buf),
                "\nRound-off check: %d copies of this run (same seed), each with its initial "
                "angles offset by %.3g rad (std per joint, seeded, far below the encoder count): "
                "%zu of %zu figures move.\n",
                check["runs"].get<int>(), check["size"].get<double>(), moved.size(), f.size());
  std::string s = buf;
  if (!check["failed"].empty())
    s += "  " + std::to_string(check["failed"].size()) +
         " copies FAILED (metrics.json roundoff_check.failed); the spread is over the others\n";
  const size_t shown = std::min<size_t>(moved.size(), 8);
  if (shown) s += "  largest relative spreads (max - min over the runs, / |value|):\n";
  for (size_t i = 0; i < shown; ++i) {
    const json& e = f[moved[i].second];
    std::snprintf(buf, sizeof(buf), "    %-48s %12.6g  [%.6g, %.6g]  %.2g\n",
                  moved[i].second.c_str(), e["value"].get<double>(), e["min"].get<double>(),
                  e["max"].get<double>(), moved[i].first);
    s += buf;
  }
  s += "  every figure's range: metrics.json roundoff_check.figures\n";
  return s;
}

}  // namespace armbench
