// Reports over replicates (runner/ensemble.h): every figure of metrics.json summarised over
// the replicates (mean, sd, standard error, 95 % Student-t interval), ensemble.csv (one row
// per replicate and figure), Table 2 with intervals and three-valued claims, the controller
// claims as fractions of setpoint draws with Wilson intervals, and the noise study's verdict
// counts per sweep cell.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runner/ensemble.h"
#include "runner/output_dir.h"

namespace armbench {

// Every numeric leaf of each replicate's metrics, by JSON path
// ("observers.linear.tau_error_max[0]"); NaN where a replicate failed or the figure is null (e.g. a
// joint that never settles).
using FigureTable = std::map<std::string, std::vector<double>>;
FigureTable CollectFigures(const std::vector<nlohmann::json>& metrics);

// {path: {mean, sd, se, ci95: [low, high], n}} over the finite values of each figure.
nlohmann::json SummarizeFigures(const FigureTable& figures);

// run,replicate,seed,draw,figure,value: one row per replicate and figure.
void WriteEnsembleCsv(const std::vector<EnsembleRun>& runs, const std::vector<Replicate>& reps,
                      const std::string& path);

// Fills metrics (ensemble description, per-run figure summaries and study tables) and returns
// the printed report.
std::string EnsembleReport(const Scenario& parent, const std::vector<EnsembleRun>& runs,
                           const std::vector<Replicate>& reps, nlohmann::json& metrics,
                           const OutputDir& out);

// Table 2 over the replicates of one run: per cell mean and 95 % interval beside the paper,
// paired differences against the baseline for every other observer, improvements with
// intervals, claims T1-T4 with per-joint verdict counts. Null table when the pair is absent.
std::string ObserverTable2Ensemble(const EnsembleRun& run, nlohmann::json& table);

}  // namespace armbench
