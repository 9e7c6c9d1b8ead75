// SPDX-License-Identifier: MIT
// The observer study's entry in the study table (report "observer_table2"): Table 2 of each
// run, or of each run over seed replicates, beside the paper's numbers, with claims T1-T4.
#include "studies/study.h"
#include "core/error.h"
#include "studies/observer/calibration/calibrate.h"
#include "studies/observer/observer_pair.h"
#include "studies/observer/observer_study.h"
#include "studies/observer/robustness/observer_robustness.h"
#include "studies/sweep_summary.h"

namespace armbench {
using nlohmann::json;

namespace {

// Every single run needs the paper's pair of observer kinds (pair.* choose among them).
void ObserverAccepts(const Scenario& s, const std::string& file) {
  const bool single = s.variants.is_null() && s.sweep.is_null();
  if (!single) return;  // each child is checked as the single run it is
  bool linear = false, stsmo = false;
  for (const auto& o : s.observers) linear |= o.kind == "linear", stsmo |= o.kind == "stsmo";
  if (!linear || !stsmo)
    throw InputError(
        file, "report",
        "observer_table2 needs a linear and an stsmo observer in every run; this "
        "run has " +
            std::string(!linear && !stsmo ? "neither" : (linear ? "no stsmo" : "no linear")));
}

PostRunHook ObserverAnalysis(const Scenario&) { return Table2Hook(); }

// One run: its Table 2; variants: one Table 2 per run; a sweep: the sweep's summary.
std::string ObserverReport(const Scenario& parent, const std::vector<ChildResult>& runs,
                           json& metrics, ResultTree& out) {
  if (!parent.sweep.is_null()) return SweepSummary(parent, runs, metrics, out);
  if (runs.size() == 1 && runs[0].spec.label.empty()) {
    if (metrics.contains("table2_diverged"))
      return FormatDivergedTable2(metrics["table2_diverged"]);
    if (!metrics.contains("table2")) return "";
    // The round-off check re-judges the claims first, so the ledger prints those verdicts.
    const std::string spread =
        metrics.contains("roundoff_check")
            ? Table2RoundoffReport(metrics["table2"], metrics["roundoff_check"])
            : "";
    return FormatObserverTable2(metrics["table2"]) + spread;
  }
  std::string text;
  for (const auto& c : runs)
    if (c.failure.empty() && c.metrics.contains("table2"))
      text += "== " + c.spec.label + "\n" + FormatObserverTable2(c.metrics["table2"]);
    else if (c.failure.empty() && c.metrics.contains("table2_diverged"))
      text += "== " + c.spec.label + "\n" + FormatDivergedTable2(c.metrics["table2_diverged"]);
  return text;
}

void ObserverFigures(const std::string& dir, const json& metrics, const figures::FigureOptions& o,
                     figures::FigureSet& set) {
  if (metrics.contains("table2")) figures::AddObserverFigures(dir, o, set);
}

}  // namespace

const StudyInfo& ObserverTable2StudyInfo() {
  static const StudyInfo info{
      "observer_table2",
      "observer study: Table 2 (linear vs sliding-mode torque error), Figs. 2-4, claims T1-T4",
      &ObserverAccepts,
      "observer_table2",
      &ObserverAnalysis,
      &ObserverReport,
      &Table2EnsembleRun,
      &NoiseStudyEnsembleReport,  // a sweep of replicates: its cells' claims
      &ObserverFigures,
      &ObserverStudyUnits,
      &ObserverTables,
      {"scenarios/er3_table2.json", "scenarios/er3_table2_paper_regime.json",
       "scenarios/er3_table2_per_joint_regime.json", "scenarios/ur5e_table2.json"},
      {"er3_table2.json"},
      ObserverHeadline(),
      "Observer study: Table 2 (STSMO vs linear observer on the ER3)",
      nullptr,
      {"observer", &ObserverInitScenario},
      {ObserverPairSection()},
      &robustness::ObserverRobustnessCommand,
      &calibration::CalibrateCommand};
  return info;
}

}  // namespace armbench
