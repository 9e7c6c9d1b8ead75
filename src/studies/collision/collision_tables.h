// SPDX-License-Identifier: MIT
// The collision study's tables as StudyInfo::tables declares them (collision_tables.cc).
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "figures/result_table.h"

namespace armbench {

void CollisionTables(const nlohmann::json& metrics, std::vector<figures::ResultTable>& out);

}  // namespace armbench
