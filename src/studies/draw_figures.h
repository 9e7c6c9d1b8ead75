// SPDX-License-Identifier: MIT
// The figures of a result directory, drawn from its files only (metrics.json, scenario.json,
// timeseries.csv, summary.csv and the same in each child directory), so they can be drawn for
// any existing result: every study of the table adds what the directory holds of it (observer
// run: Fig. 2-4; controller study: Fig. 1-10 per controller and a comparison; sweep: the
// regime map), then the ensemble figures every result with replicates gets.
#pragma once

#include <string>
#include <vector>

#include "figures/figures.h"

namespace armbench::figures {

// Writes DIR/figures/ and draws every figure; returns them (empty when the directory holds
// nothing to draw). Throws InputError for a missing or malformed file (naming it).
std::vector<Figure> DrawFigures(const std::string& dir, const FigureOptions& options);

}  // namespace armbench::figures
