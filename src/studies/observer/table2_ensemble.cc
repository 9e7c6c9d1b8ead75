// SPDX-License-Identifier: MIT
// Table 2 over replicates: every cell as mean and 95 % Student-t interval beside the paper's
// number, the paired difference (observer - baseline, same replicate) per joint with its
// interval for every other observer, the improvement (baseline - proposed) / baseline per
// replicate with its interval, and claims T1-T4 judged joint by joint with three-valued verdicts.
#include <cmath>
#include <cstdio>

#include "core/number_text.h"
#include "stats/summary.h"
#include "stats/verdict.h"
#include "studies/claims.h"
#include "studies/ensemble_summary.h"
#include "studies/interval_json.h"
#include "studies/observer/observer_pair.h"
#include "studies/observer/observer_study.h"
#include "studies/observer/paper_values.h"
#include "studies/paper_setup.h"

namespace armbench {
using nlohmann::json;
using stats::Interval;

namespace {

// Values of metrics[*] at `get` over the replicates that succeeded.
template <class Get>
std::vector<double> Column(const std::vector<json>& ms, const Get& get) {
  std::vector<double> v;
  for (const auto& m : ms)
    if (!m.is_null() && m.contains("table2")) v.push_back(get(m));
  return v;
}

json Cell(const Interval& i) { return IntervalCell(i); }

std::string Show(const Interval& i, const char* fmt) {
  const std::string a = ReadableNumber(fmt, i.estimate);
  if (i.identical) return a + " (one run)";
  if (!i.defined) return a + " (no CI)";
  return a + "±" + ReadableNumber(fmt, (i.high - i.low) / 2);
}

std::string ShowRange(const Interval& i) {
  char buf[160];
  const std::string e = ReadableNumber("%+.3f", i.estimate);
  if (i.identical)
    std::snprintf(buf, sizeof(buf), "%s (one run)", e.c_str());
  else if (!i.defined)
    std::snprintf(buf, sizeof(buf), "%s", e.c_str());
  else
    std::snprintf(buf, sizeof(buf), "%s [%s, %s]", e.c_str(),
                  ReadableNumber("%+.3f", i.low).c_str(), ReadableNumber("%+.3f", i.high).c_str());
  return buf;
}

std::string Pad(const std::string& s, size_t w) {
  // Width in characters, counting the 2-byte '±' as one.
  size_t len = 0;
  for (unsigned char c : s) len += (c & 0xC0) != 0x80;
  return s + std::string(len < w ? w - len : 1, ' ');
}

// What every step of the ensemble Table 2 reads: the pair, the replicates' metrics and how
// intervals are formed.
struct Table2Ensemble {
  const Scenario& s;
  std::string bid, pid;  // baseline and proposed observer ids
  const std::vector<json>& ms;
  bool paper;    // the paper's setup: its numbers shown beside ours
  bool one_run;  // every replicate bit-identical: point estimates
  size_t reps;
  size_t wide;  // room for " (one run)" in the cells
};

// The replicates' tau_error_<stat>[j] of observer `id`.
std::vector<double> Errors(const Table2Ensemble& c, const std::string& id, const char* stat,
                           int j) {
  return Column(c.ms, [&](const json& m) {
    const json& o = m["observers"][id];  // a diverged observer has no figures: NaN
    const std::string key = std::string("tau_error_") + stat;
    return o.contains(key) ? o[key][j].get<double>() : std::nan("");
  });
}

Interval ReplicateMean(const Table2Ensemble& c, const std::vector<double>& x) {
  return c.one_run ? stats::AsOneRun(stats::MeanInterval(x)) : stats::MeanInterval(x);
}

Interval Paired(const Table2Ensemble& c, const std::vector<double>& a,
                const std::vector<double>& b) {
  const Interval d = stats::PairedDifferenceInterval(a, b);
  return c.one_run ? stats::AsOneRun(d) : d;
}

std::string Table2EnsembleHeader(const Table2Ensemble& c) {
  std::string text;
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "Table 2 over %zu replicates: torque estimation error (N m), mean ± 95%% CI "
                "half-width%s;\nbaseline '%s', proposed '%s'; diff = observer - baseline on the "
                "same replicate [95%% CI]\n",
                c.reps, c.paper ? ", [paper]" : "", c.bid.c_str(), c.pid.c_str());
  text += buf;
  if (c.reps < 2) text += "(fewer than 2 replicates: point estimates, no interval)\n";
  if (c.one_run)
    text += "(every replicate is bit-identical to the first: one run repeated " +
            std::to_string(c.reps) +
            " times (e.g. no sensor noise), so every figure is ONE run's point estimate, with no "
            "interval and no verdict from replicates; initial.perturbation makes the seeds "
            "differ)\n";
  return text;
}

// The verdict tallies of claims T1-T4 and the per-joint differences their evidence shows.
struct Table2Tallies {
  stats::VerdictCounts t1, t2, t3, t4;
  std::string diff_text[2];  // the proposed - baseline interval per joint, max and RMS
};

// One joint's row of the max or RMS block: every observer's mean, every other observer's paired
// difference with the baseline, the improvement of the proposed one and its verdict.
std::string Table2JointRow(const Table2Ensemble& c, const char* stat, int j, json& block,
                           json& table, Table2Tallies& t) {
  const bool is_max = std::string(stat) == "max";
  const double* pb = is_max ? paper::kMaxLinear : paper::kRmsLinear;
  const double* pp = is_max ? paper::kMaxSliding : paper::kRmsSliding;
  std::string text;
  char buf[256];
  std::snprintf(buf, sizeof(buf), "%-7d", j + 1);
  text += buf;
  for (const auto& o : c.s.observers) {
    const Interval i = ReplicateMean(c, Errors(c, o.id, stat, j));
    block[o.id].push_back(Cell(i));
    std::string cell = Show(i, "%.3f");
    if (c.paper && (o.id == c.bid || o.id == c.pid)) {
      cell += " [" + ReadableNumber("%.3f", (o.id == c.bid ? pb : pp)[j]) + "]";
      text += Pad(cell, 24 + c.wide);
    } else {
      text += Pad(cell, 15 + c.wide);
    }
  }
  Interval d_proposed;
  for (const auto& o : c.s.observers) {
    if (o.id == c.bid) continue;
    const Interval d = Paired(c, Errors(c, o.id, stat, j), Errors(c, c.bid, stat, j));
    block["difference"][o.id].push_back(Cell(d));
    if (o.id == c.pid) d_proposed = d;
    text += Pad(ShowRange(d), 32);
  }
  // Improvement per replicate: (baseline - proposed) / baseline, in percent.
  const std::vector<double> eb = Errors(c, c.bid, stat, j), ep = Errors(c, c.pid, stat, j);
  std::vector<double> imp(eb.size());
  for (size_t k = 0; k < eb.size(); ++k) imp[k] = eb[k] > 0 ? 100.0 * (eb[k] - ep[k]) / eb[k] : 0.0;
  const Interval ii = ReplicateMean(c, imp);
  block["improvement_percent"].push_back(Cell(ii));
  std::string cell = Show(ii, "%.1f");
  if (c.paper) {
    const double pi = 100.0 * (pb[j] - pp[j]) / pb[j];
    // The paper's cells beside ours, so every number a table shows is in metrics.json.
    json& pj = table["paper"][std::string(stat) + "_error"];
    pj["baseline"].push_back(pb[j]);
    pj["proposed"].push_back(pp[j]);
    pj["improvement_percent"].push_back(pi);
    std::snprintf(buf, sizeof(buf), " [%.1f]", pi);
    cell += buf;
    t.t3.Add(stats::InsideBand(ii, pi - 10, pi + 10), stats::PointInsideBand(ii, pi - 10, pi + 10));
  }
  text += Pad(cell, 26);
  t.diff_text[is_max ? 0 : 1] += (j ? "; " : "") + ShowRange(d_proposed);
  const stats::Verdict v = stats::BelowBoundary(d_proposed);
  (is_max ? t.t1 : t.t2).Add(v, stats::PointSide(d_proposed));
  block["verdict"].push_back(stats::VerdictName(v));
  return text + stats::VerdictName(v) + "\n";
}

// The max or the RMS block: its column heads, then one row per joint.
std::string Table2StatBlock(const Table2Ensemble& c, const char* stat, json& table,
                            Table2Tallies& t) {
  const bool is_max = std::string(stat) == "max";
  json block = json::object();
  std::string text = std::string("\n") + (is_max ? "max error" : "RMS error") + "\njoint  ";
  for (const auto& o : c.s.observers)
    text += Pad(o.id, (c.paper && (o.id == c.bid || o.id == c.pid) ? 24 : 15) + c.wide);
  for (const auto& o : c.s.observers)
    if (o.id != c.bid) text += Pad("diff " + o.id, 32);
  text += Pad(c.paper ? "improvement % [paper]" : "improvement %", 26) + "verdict\n";
  for (int j = 0; j < c.s.n; ++j) text += Table2JointRow(c, stat, j, block, table, t);
  table[std::string(stat) + "_error"] = block;
  return text;
}

// T4: roughness of the STSMO velocity estimate vs the finite difference, paired per replicate.
// Returns the differences per joint as text.
std::string VelocityRoughness(const Table2Ensemble& c, json& table, Table2Tallies& t) {
  json t4_cells = json::array();
  std::string t4_text;
  for (int j = 0; j < c.s.n; ++j) {
    auto rough = [&](const char* key) {
      return Column(c.ms,
                    [&](const json& m) { return m["table2"]["velocity"][key][j].get<double>(); });
    };
    const Interval d = Paired(c, rough("stsmo_roughness"), rough("finite_difference_roughness"));
    t.t4.Add(stats::BelowBoundary(d), stats::PointSide(d));
    t4_cells.push_back(Cell(d));
    t4_text += (j ? "; " : "") + ShowRange(d);
  }
  table["velocity_roughness_difference"] = t4_cells;
  return t4_text;
}

json Table2Claims(const Table2Ensemble& c, const Table2Tallies& t, const std::string& t4_text) {
  json claims = json::array();
  const std::string per_joint = "per joint: 95% CI of (" + c.pid + " - " + c.bid + ") below 0";
  claims.push_back(CountedClaim("T1", "sliding-mode max error below linear on every joint",
                                per_joint + " (max error)", "6 of 6 joints",
                                "diff per joint " + t.diff_text[0] + " N m", t.t1, "joints"));
  claims.push_back(CountedClaim("T2", "sliding-mode RMS error below linear on every joint",
                                per_joint + " (RMS error)", "6 of 6 joints",
                                "diff per joint " + t.diff_text[1] + " N m", t.t2, "joints"));
  if (c.paper)
    claims.push_back(CountedClaim(
        "T3", "per-joint improvement percentages",
        "per joint and statistic: 95% CI of our improvement inside the paper's +-10 points "
        "(reproduced), wholly outside (contradicted)",
        "improvements from the paper's rows (Table 2 above)",
        "improvement % with 95% CI: Table 2 above", t.t3,
        "joint-statistics (6 joints x max, RMS)"));
  claims.push_back(CountedClaim(
      "T4", "STSMO velocity estimate smoother than the finite difference",
      "per joint: 95% CI of (STSMO roughness - finite-difference roughness) below 0",
      "smoother (Fig. 4)", "roughness difference per joint " + t4_text + " rad/s", t.t4, "joints"));
  return claims;
}

// Every other observer against the baseline, judged the same way: comparisons beyond the
// paper, kept apart from its claims (a user's observer adds none to the paper's tally).
json OtherObserverComparisons(const Table2Ensemble& c, const json& table) {
  json comparisons = json::array();
  for (const auto& o : c.s.observers) {
    if (o.id == c.bid || o.id == c.pid) continue;
    for (const char* stat : {"max", "rms"}) {
      stats::VerdictCounts k;
      for (const auto& v : table[std::string(stat) + "_error"]["difference"][o.id])
        k.Add(stats::BelowBoundary(IntervalFromCell(v)), stats::PointSide(IntervalFromCell(v)));
      comparisons.push_back(CountedClaim(
          o.id + "." + stat, o.id + " " + stat + " error below " + c.bid + " on every joint",
          "per joint: 95% CI of (" + o.id + " - " + c.bid + ") below 0", "(not in the paper)",
          "column 'diff " + o.id + "' of Table 2 above", k, "joints"));
    }
  }
  return comparisons;
}

// The claims ledger (the paper's setup) or the setup note, then the comparisons.
std::string Table2Ledger(const Table2Ensemble& c, const json& table, const json& claims,
                         const json& comparisons) {
  std::string text;
  if (c.paper) {
    text += "\nClaims ledger (observer paper, over " + std::to_string(c.reps) + " replicates):\n";
    text += VerdictRuleText();
    text += FormatClaims(claims);
  } else {
    text += "\n" + table["setup"].get<std::string>() + ".\n";
    text += VerdictRuleText();
  }
  if (!comparisons.empty())
    text += std::string(c.paper ? "\nComparisons beyond the paper (other observers against '" +
                                      c.bid + "', not the paper's claims):\n"
                                : "\nComparisons:\n") +
            FormatClaims(comparisons, "comparisons");
  return text;
}

}  // namespace

std::string ObserverTable2Ensemble(const EnsembleRun& run, json& table) {
  const Scenario& s = run.scenario;
  const int b = FindPairObserver(s, SectionOf<ObserverPair>(s).baseline),
            p = FindPairObserver(s, SectionOf<ObserverPair>(s).proposed);
  table = nullptr;
  if (b < 0 || p < 0 || b == p) return "";
  // Replicates that are one run repeated (no sensor noise, no initial.perturbation) give point
  // estimates: no interval, no verdict (stats::AsOneRun).
  const bool one_run = AllReplicatesIdentical(run);
  const Table2Ensemble c{s,
                         s.observers[b].id,
                         s.observers[p].id,
                         run.metrics,
                         s.n == 6 && RunsModel(s, kObserverPaperModelSha256),
                         one_run,
                         Column(run.metrics, [](const json&) { return 0.0; }).size(),
                         one_run ? size_t{7} : size_t{0}};
  table = json::object();
  table["baseline"] = c.bid;
  table["proposed"] = c.pid;
  table["replicates"] = c.reps;
  std::string text = Table2EnsembleHeader(c);
  Table2Tallies t;
  for (const char* stat : {"max", "rms"}) text += Table2StatBlock(c, stat, table, t);
  const std::string t4_text = VelocityRoughness(c, table, t);
  json claims = Table2Claims(c, t, t4_text);
  json comparisons = OtherObserverComparisons(c, table);
  if (!c.paper) {  // the pair's comparisons first, then the other observers'
    for (auto& claim : claims) claim["paper"] = "(not the paper's setup)";
    comparisons.insert(comparisons.begin(), claims.begin(), claims.end());
    claims = json::array();
    table["setup"] = NotPaperSetupNote("models/er3.xml", "observers");
  }
  table["claims"] = claims;
  if (!comparisons.empty()) table["comparisons"] = comparisons;
  return text + Table2Ledger(c, table, claims, comparisons);
}

std::string Table2EnsembleRun(const EnsembleRun& run, json& m) {
  json t;
  const std::string text = ObserverTable2Ensemble(run, t);
  if (!t.is_null()) m["table2_ensemble"] = t;
  return text;
}

}  // namespace armbench
