// The two studies' reports: the tables and claims ledgers printed after a run and stored in
// metrics.json. Per-run analysis runs while the run's full record is in memory; study reports
// combine the metrics of several runs.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runner/batch.h"
#include "runner/output_dir.h"
#include "runner/record.h"
#include "runner/runner.h"

namespace armbench {

// Observer study, per run: when the run has a `linear` and an `stsmo` observer, adds
// metrics["table2"] (Table 2 in the paper's layout with the paper's numbers, improvements,
// claims T1-T4) and, when `subdir` is non-null, writes the data behind Fig. 3
// (fig3_error_histograms.csv) and Fig. 4 (fig4_velocity.csv) into out/<subdir>.
void AnalyzeObserverRun(const PreparedRun& run, const Record& record, nlohmann::json& metrics,
                        const OutputDir* out, const std::string* subdir);
// Table 2 and the claims ledger as printed text, from metrics["table2"].
std::string FormatObserverTable2(const nlohmann::json& table2);

// Controller study over the variants of one scenario (one controller each): the metrics table,
// the bound of eq. (22) per saturated controller and the claims ledger C1-C6 for the claims
// whose controllers are present. Returns the text; fills `report`.
// `kappa_g`, when given, is the plant's max |g_i(q)| (computed once for many calls).
std::string ControllerStudyReport(const Scenario& parent, const std::vector<ChildResult>& runs,
                                  nlohmann::json& report, const Eigen::VectorXd* kappa_g = nullptr);
// The plant's kappa_g of eq. (8) over a dense grid (n <= 3; empty otherwise).
Eigen::VectorXd PlantGravityBounds(const Scenario& s);

// A sweep: one summary row per combination (also written to out/summary.csv).
std::string SweepReport(const Scenario& parent, const std::vector<ChildResult>& runs,
                        nlohmann::json& report, const OutputDir& out);

}  // namespace armbench
