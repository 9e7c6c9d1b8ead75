// SPDX-License-Identifier: MIT
// The observer study (Cong, Cheng, Hu 2022): Table 2 of one run, Table 2 over seed replicates,
// and the noise study (a sweep of noise x model mismatch, claims per cell), with Figs. 2-4.
// Two entries of the study table: report "observer_table2" and report "sweep".
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "figures/figure_set.h"
#include "figures/figures.h"
#include "figures/result_table.h"
#include "runner/ensemble.h"
#include "studies/arm_sizing.h"
#include "runner/result_tree.h"
#include "runner/run_view.h"

namespace armbench {

// Per run, when the run has the pair (pair.baseline / pair.proposed): metrics["table2"]
// (Table 2 in the paper's layout with the paper's numbers, improvements, claims T1-T4) and,
// when the run keeps files, the data behind Fig. 3 (fig3_error_histograms.csv) and Fig. 4
// (fig4_velocity.csv).
// Its Fig. 4 statistics come from run.stream when Table2Hook made it, else from run.record.
void AnalyzeTable2Run(const RunView& run, RunAnalysis& out);
// AnalyzeTable2Run as a post-run hook that streams (needs no record; Fig. 3/4 data are written
// only when the run kept its record for its time series).
PostRunHook Table2Hook();
// Table 2 and the claims ledger as printed text, from metrics["table2"].
std::string FormatObserverTable2(const nlohmann::json& table2);
// A run whose pair had an observer diverge gets metrics["table2_diverged"] instead: which
// observers diverged when, and claims T1-T4 with the verdict "diverged". As printed text:
std::string FormatDivergedTable2(const nlohmann::json& table2_diverged);

// Table 2 of one run beside its round-off check (metrics["roundoff_check"], studies/
// roundoff_check.h): the printed spread block; re-judges claims T1-T4 in `table2` so that an
// item counts only when every run agrees (verdict "undecided (inside the round-off spread)"
// otherwise; the single run's own verdict kept as verdict_unperturbed).
std::string Table2RoundoffReport(nlohmann::json& table2, const nlohmann::json& check);

// Table 2 over the replicates of one run: per cell mean and 95 % interval beside the paper,
// paired differences against the baseline for every other observer, improvements with
// intervals, claims T1-T4 with per-joint verdict counts. Null table when the pair is absent.
std::string ObserverTable2Ensemble(const EnsembleRun& run, nlohmann::json& table);
// The same as a study's per-run ensemble table: m["table2_ensemble"].
std::string Table2EnsembleRun(const EnsembleRun& run, nlohmann::json& m);

// The noise study over replicates: one row per sweep cell with, per claim (T1, T2, T4), the
// joints reproduced / undecided / contradicted; metrics["report"]["rows"] and summary.csv.
std::string NoiseStudyEnsembleReport(const Scenario& parent, const EnsembleResult& e,
                                     nlohmann::json& metrics, ResultTree& out);

// Adds the units of the study's figures (table2*, the sweep's rows) to `units`.
void ObserverStudyUnits(const nlohmann::json& metrics, nlohmann::json& units);

// Table 2's two statistics of the torque estimation error: the ensemble figure's panels.
inline const std::vector<std::string>& ObserverHeadline() {
  static const std::vector<std::string> m{"observers.*.tau_error_max", "observers.*.tau_error_rms"};
  return m;
}

// Table 2 as a paper prints it (studies/observer/tables.cc): of one run (metrics["table2"])
// ours beside the paper's; over replicates (metrics["table2_ensemble"]) mean, 95 % interval,
// paired differences, improvement and verdict per joint, and the velocity roughness.
void ObserverTables(const nlohmann::json& metrics, std::vector<figures::ResultTable>& out);

// `armbench init`'s starting scenario of this study for an arm (StudyInfo::init).
nlohmann::json ObserverInitScenario(const InitArm& arm);

namespace figures {
// Fig. 2, 3, 4 of a run with metrics["table2"] (studies/observer/figures.cc).
void AddObserverFigures(const std::string& dir, const FigureOptions& options, FigureSet& set);
}  // namespace figures

}  // namespace armbench
