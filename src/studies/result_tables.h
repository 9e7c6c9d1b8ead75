// SPDX-License-Identifier: MIT
// The tables every study declares for a result (StudyInfo::tables), gathered in study order:
// what report.html shows under "Tables" and what DIR/tables/ holds as CSV and LaTeX.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "figures/result_table.h"
#include "runner/result_tree.h"

namespace armbench {

std::vector<figures::ResultTable> StudyTables(const nlohmann::json& metrics);

// tables/<id>.csv and tables/<id>.tex for every table of the result (metrics.json final,
// units included); nothing when the result has none.
void AddTableFiles(const nlohmann::json& metrics, ResultTree& out);

}  // namespace armbench
