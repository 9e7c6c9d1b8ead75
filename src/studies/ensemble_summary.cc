// SPDX-License-Identifier: MIT
// Figures over replicates, ensemble.csv, and the study's tables over replicates.
#include "studies/ensemble_summary.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "stats/summary.h"

namespace armbench {
using nlohmann::json;

namespace {

void Flatten(const json& v, const std::string& path, size_t k, size_t count, FigureTable& out) {
  if (v.is_number()) {
    auto& vals = out[path];
    if (vals.empty()) vals.assign(count, std::numeric_limits<double>::quiet_NaN());
    vals[k] = v.get<double>();
  } else if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) {
      if (path.empty() && it.key() == "steps") continue;
      const std::string p = path.empty() ? it.key() : path + "." + it.key();
      if (p == "table2.paper") continue;  // the paper's numbers, not ours
      Flatten(it.value(), p, k, count, out);
    }
  } else if (v.is_array()) {
    for (size_t i = 0; i < v.size(); ++i)
      Flatten(v[i], path + "[" + std::to_string(i) + "]", k, count, out);
  } else if (v.is_null() && !path.empty()) {
    auto& vals = out[path];  // a null figure (never settled) counts as missing
    if (vals.empty()) vals.assign(count, std::numeric_limits<double>::quiet_NaN());
  }
}

}  // namespace

FigureTable CollectFigures(const std::vector<json>& metrics) {
  FigureTable t;
  for (size_t k = 0; k < metrics.size(); ++k)
    if (!metrics[k].is_null()) Flatten(metrics[k], "", k, metrics.size(), t);
  // Figures that are only sometimes present (a figure first seen at replicate k) already hold
  // NaN for the others: assign() filled them.
  return t;
}

json SummarizeFigures(const FigureTable& figures, bool one_run) {
  json out = json::object();
  for (const auto& [path, vals] : figures) {
    std::vector<double> x;
    for (double v : vals)
      if (std::isfinite(v)) x.push_back(v);
    const stats::Interval i =
        one_run ? stats::AsOneRun(stats::MeanInterval(x)) : stats::MeanInterval(x);
    json f{{"mean", i.estimate}, {"sd", stats::SampleSd(x)}, {"se", i.se}, {"n", i.n}};
    f["ci95"] = i.defined ? json{i.low, i.high} : json(nullptr);
    if (i.identical) f["identical"] = true;
    if (x.size() != vals.size()) f["missing"] = vals.size() - x.size();
    out[path] = f;
  }
  return out;
}

bool AllReplicatesIdentical(const EnsembleRun& run) {
  if (run.metrics.size() < 2) return false;
  for (const auto& m : run.metrics)
    if (m.is_null()) return false;
  for (const auto& [path, vals] : CollectFigures(run.metrics))
    for (double v : vals)  // NaN (a figure missing in both) counts as equal
      if (!(v == vals[0]) && !(std::isnan(v) && std::isnan(vals[0]))) return false;
  return true;
}

std::string EnsembleCsv(const std::vector<EnsembleRun>& runs, const std::vector<Replicate>& reps) {
  std::ostringstream f;  // a file of the result tree (runner/result_tree.h)
  f << "run,replicate,seed,draw,figure,value\n";
  char buf[64];
  for (const auto& r : runs) {
    const FigureTable t = CollectFigures(r.metrics);
    for (size_t k = 0; k < reps.size(); ++k) {
      for (const auto& [fig, vals] : t) {
        if (!std::isfinite(vals[k])) continue;
        std::snprintf(buf, sizeof(buf), "%.17g", vals[k]);
        f << r.spec.label << "," << k + 1 << "," << reps[k].seed << ","
          << (reps[k].draw >= 0 ? std::to_string(reps[k].draw + 1) : std::string()) << "," << fig
          << "," << buf << "\n";
      }
    }
  }
  return f.str();
}

std::string EnsembleReport(const Scenario& parent, const EnsembleResult& e, const StudyInfo& study,
                           json& metrics, ResultTree& out) {
  const std::vector<EnsembleRun>& runs = e.runs;
  const std::vector<Replicate>& reps = e.replicates;
  out.Add("ensemble.csv", EnsembleCsv(runs, reps));
  // The members' draws (a study section's, StudySection::member_draws): draw-major, so the last
  // replicate has the last draw.
  const int draws = reps.empty() || reps.back().draw < 0 ? 0 : reps.back().draw + 1;
  metrics["ensemble"] = {{"replicates", reps.size()},
                         {"seeds", parent.seeds},
                         {"first_seed", parent.first_seed},
                         {"setpoint_draws", draws},
                         {"interval", "95% Student-t over replicates"}};
  if (draws > 0) {  // every draw's q0 / q_d, so that any one reruns alone
    json draws = json::array();
    for (const auto& r : reps)
      if (r.index % parent.seeds == 0)
        draws.push_back({{"draw", r.draw + 1},
                         {"q0", std::vector<double>(r.q0.data(), r.q0.data() + r.q0.size())},
                         {"q_d", std::vector<double>(r.q_d.data(), r.q_d.data() + r.q_d.size())}});
    metrics["ensemble"]["draws"] = draws;
  }
  std::string text;
  char buf[256];
  std::snprintf(buf, sizeof(buf), "Ensemble %s: %zu run%s x %zu replicate%s (seeds %llu..%llu%s)\n",
                parent.name.c_str(), runs.size(), runs.size() == 1 ? "" : "s", reps.size(),
                reps.size() == 1 ? "" : "s", static_cast<unsigned long long>(parent.first_seed),
                static_cast<unsigned long long>(parent.first_seed + parent.seeds - 1),
                draws > 0 ? (", " + std::to_string(draws) + " setpoint draws").c_str() : "");
  text += buf;
  if (reps.size() == 1) text += "One replicate: every figure is a point estimate, no interval.\n";
  const bool single = runs.size() == 1 && runs[0].spec.label.empty();
  json per_run = json::object();
  for (const auto& r : runs) {
    json m;
    m["figures"] = SummarizeFigures(CollectFigures(r.metrics), AllReplicatesIdentical(r));
    if (study.ensemble_run) {
      const std::string tt = study.ensemble_run(r, m);
      if (parent.sweep.is_null() && !tt.empty())  // a sweep's cells: the study's summary below
        text += (single ? "" : "== " + r.spec.label + "\n") + tt;
    }
    if (single)
      for (auto it = m.begin(); it != m.end(); ++it) metrics[it.key()] = it.value();
    else
      per_run[r.spec.label] = m;
  }
  if (!single) metrics["runs"] = per_run;
  if (study.ensemble_report) text += study.ensemble_report(parent, e, metrics, out);
  return text;
}

}  // namespace armbench
