// The study reports of an ensemble with several runs: the controller study over setpoint
// draws, and a sweep (the noise study) with verdict counts per cell.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runner/ensemble.h"
#include "runner/output_dir.h"

namespace armbench {

// Claims C1-C6 and S on every replicate (draw), each reported as the fraction of draws where it
// holds with a 95 % Wilson interval, and the failing draws named with their q0 / q_d.
std::string ControllerDrawsReport(const Scenario& parent, const std::vector<EnsembleRun>& runs,
                                  const std::vector<Replicate>& reps, nlohmann::json& report);

// One row per sweep cell: per claim (T1, T2, T4) the joints reproduced / undecided /
// contradicted over the cell's replicates; summary.csv with numeric columns.
std::string SweepEnsembleReport(const Scenario& parent, const std::vector<EnsembleRun>& runs,
                                const nlohmann::json& per_run, nlohmann::json& report,
                                const OutputDir& out);

}  // namespace armbench
