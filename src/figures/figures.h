// Figures of a result directory, drawn from its files only (metrics.json, scenario.json,
// timeseries.csv, summary.csv and the same in each child directory), so they can be drawn for
// any existing result. Which figures depends on what the directory holds:
//   observer run (metrics.json has table2): Fig. 2, 3, 4 of the observer paper;
//   controller study (report.runs, children with timeseries.csv): Fig. 1-10 of the controller
//   paper per controller, and one comparison of all controllers;
//   sweep (report.rows): the regime map of claim verdicts; ensembles (objects with "mean" and
//   an interval anywhere in metrics.json): means with interval bars.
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

// Writes DIR/figures/ and draws every figure; returns them (empty when the directory holds
// nothing to draw). Throws InputError for a missing or malformed file (naming it).
std::vector<Figure> DrawFigures(const std::string& dir, const FigureOptions& options);

// Per kind of result directory (each adds its figures to `set`; used by DrawFigures).
void AddObserverFigures(const std::string& dir, const FigureOptions& options, FigureSet& set);
void AddControllerFigures(const std::string& dir, const FigureOptions& options, FigureSet& set);
void AddSweepFigures(const std::string& dir, const FigureOptions& options, FigureSet& set);
void AddEnsembleFigures(const std::string& dir, const FigureOptions& options, FigureSet& set);

}  // namespace armbench::figures
