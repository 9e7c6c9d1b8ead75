// SPDX-License-Identifier: MIT
// What every ensemble gets, whatever its study (runner/ensemble.h): every figure of
// metrics.json summarised over the replicates (mean, sd, standard error, 95 % Student-t
// interval) and ensemble.csv (one row per replicate and figure); then the study's own tables
// over replicates (StudyInfo::ensemble_run, ensemble_report).
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runner/ensemble.h"
#include "runner/result_tree.h"
#include "studies/study.h"

namespace armbench {

// Every numeric leaf of each replicate's metrics, by JSON path
// ("observers.linear.tau_error_max[0]"); NaN where a replicate failed or the figure is null (e.g. a
// joint that never settles).
using FigureTable = std::map<std::string, std::vector<double>>;
FigureTable CollectFigures(const std::vector<nlohmann::json>& metrics);

// {path: {mean, sd, se, ci95: [low, high], n}} over the finite values of each figure; with
// `one_run` (the replicates are one run repeated, AllReplicatesIdentical) every figure has
// ci95 null and "identical": true: a point estimate (studies/interval_json.h).
nlohmann::json SummarizeFigures(const FigureTable& figures, bool one_run = false);

// True when the run has at least two replicates and every figure of every replicate equals the
// first replicate's exactly (e.g. seeds of a noise-free run): the ensemble is one run repeated.
bool AllReplicatesIdentical(const EnsembleRun& run);

// run,replicate,seed,draw,figure,value: one row per replicate and figure.
std::string EnsembleCsv(const std::vector<EnsembleRun>& runs, const std::vector<Replicate>& reps);

// Writes ensemble.csv, fills metrics (ensemble description, per-run figure summaries and the
// study's tables) and returns the printed report.
std::string EnsembleReport(const Scenario& parent, const EnsembleResult& e, const StudyInfo& study,
                           nlohmann::json& metrics, ResultTree& out);

}  // namespace armbench
