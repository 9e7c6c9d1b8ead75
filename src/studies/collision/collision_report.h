// SPDX-License-Identifier: MIT
// The printed collision-detection table (report "collision"): one row per observer with
// detection rate, delay, false alarms per minute, AUC, isolation and external-torque error;
// from one run's metrics ("collision") or, with --seeds, from the ensemble's figure summaries
// (mean and 95 % Student-t interval over replicates).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace armbench {

std::string FormatCollisionTable(const nlohmann::json& collision, const std::string& name);

// `figures`: SummarizeFigures of the replicates' metrics; `first`: one replicate's metrics
// (observer ids, thresholds' origin).
std::string CollisionEnsembleTable(const nlohmann::json& figures, const nlohmann::json& first,
                                   size_t replicates);

}  // namespace armbench
