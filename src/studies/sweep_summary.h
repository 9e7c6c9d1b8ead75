// SPDX-License-Identifier: MIT
// The generic summary of a sweep, whatever the study: one row per combination of the axes
// with each observer's torque error (per joint in summary.csv, mean over joints in the printed
// table) and, when the runs carry the observer study's per-joint claim counts
// (table2.joints_holding), the joints where T1, T2 and T4 hold. Not a paper's table: any sweep
// gets it (report none), and the observer study's noise sweep (report sweep) prints it too.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runner/batch.h"
#include "runner/result_tree.h"

namespace armbench {

// Adds metrics["report"]["rows"], writes out/summary.csv, returns the printed table.
std::string SweepSummary(const Scenario& parent, const std::vector<ChildResult>& runs,
                         nlohmann::json& metrics, ResultTree& out);

}  // namespace armbench
