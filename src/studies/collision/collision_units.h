// SPDX-License-Identifier: MIT
// Units of the collision figures (metrics.json "units", StudyInfo::units). Added to a
// result only when it holds collision figures, so every other result keeps its units map.
#pragma once

#include <nlohmann/json.hpp>

namespace armbench {

// True when `metrics` (a single run, a batch with runs.*, or an ensemble with figures) holds
// collision figures.
bool HasCollisionMetrics(const nlohmann::json& metrics);

// Merges the collision units into `units` when `metrics` holds collision figures
// (StudyInfo::units).
void CollisionUnits(const nlohmann::json& metrics, nlohmann::json& units);

}  // namespace armbench
