// SPDX-License-Identifier: MIT
// Figure options, and the figures every kind of result may get whatever its study: the regime
// map of claim verdicts over a sweep's cells (report.rows) and, for ensembles (objects with
// "mean" and an interval anywhere in metrics.json), means with interval bars. A study's own
// figures live in its folder (src/studies/<name>/); studies/draw_figures.h draws them all.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "figures/figure_set.h"

namespace armbench::figures {

struct FigureOptions {
  int width = 1200;          // PNG/SVG width [px]
  int bins = 0;              // Fig. 3 bins per joint; 0 = Freedman-Diaconis from the data
  bool log_density = false;  // Fig. 3 density on a log scale
  double zoom_from = std::numeric_limits<double>::quiet_NaN();  // zoom window [s]; NaN = default
  double zoom_to = std::numeric_limits<double>::quiet_NaN();
};

// Per kind of result directory (each adds its figures to `set`).
void AddSweepFigures(const std::string& dir, const FigureOptions& options, FigureSet& set);
// `headline`: the study's metrics to show (StudyInfo::headline); empty: every metric that varies.
void AddEnsembleFigures(const std::string& dir, const FigureOptions& options, FigureSet& set,
                        const std::vector<std::string>& headline = {});

}  // namespace armbench::figures
