// SPDX-License-Identifier: MIT
// The collision study's figure: each observer's operating curve (false alarms per minute on the
// collision-free test runs against the mean detection delay, misses counted at their window's
// end, one point per threshold scale), from one run's metrics.json.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "figures/figures.h"

namespace armbench {

void CollisionFigures(const std::string& dir, const nlohmann::json& metrics,
                      const figures::FigureOptions& options, figures::FigureSet& set);

}  // namespace armbench
