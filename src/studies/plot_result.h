// SPDX-License-Identifier: MIT
// Figures (every study's, studies/draw_figures.h) and report.html for one result directory,
// from its files (used by `armbench plot DIR` and `armbench run/compare ... --plots`).
#pragma once

#include <string>
#include <vector>

#include "studies/draw_figures.h"

namespace armbench::figures {

// Draws DIR/figures/* and writes DIR/report.html; clips are shown on the page (none given: the
// clips an earlier call showed, remembered in DIR/figures/clips.txt, that still exist). Prints
// one line per directory unless quiet. Throws InputError for a missing/malformed result file.
void PlotResult(const std::string& dir, const FigureOptions& options,
                const std::vector<std::string>& clips, bool quiet);

}  // namespace armbench::figures
