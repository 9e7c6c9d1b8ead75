// SPDX-License-Identifier: MIT
// `armbench plot DIR...`: figures and report.html for existing result directories.
#include <cmath>

#include "cli/commands.h"
#include "cli/option_checks.h"
#include "core/error.h"
#include "figures/report_page.h"
#include "studies/plot_result.h"
#include "studies/study.h"

namespace armbench {
namespace {

// The index's sections: each study's own heading, in the study table's order.
std::vector<std::pair<std::string, std::string>> IndexSections() {
  std::vector<std::pair<std::string, std::string>> sections;
  for (const StudyInfo& s : StudyRegistry())
    if (s.index_heading) sections.push_back({s.name, s.index_heading});
  return sections;
}

}  // namespace

CLI::App* AddPlotCommand(CLI::App& app, PlotArgs& a) {
  CLI::App* plot = app.add_subcommand(
      "plot",
      "draw the figures (gnuplot: PNG, SVG, script, data) and report.html of result directories");
  plot->add_option("dirs", a.dirs, "result directories written by armbench run")->required();
  AddFigureOptions(plot, a.figures);
  plot->add_option("--clip", a.clips, "MP4 clip(s) to show on the report page (repeatable)");
  plot->add_option("--index", a.index,
                   "instead of drawing, write OUT/index.html linking each directory's report.html");
  plot->add_flag("--quiet", a.quiet, "no progress messages");
  return plot;
}

void AddFigureOptions(CLI::App* app, FigureArgs& f) {
  app->add_option("--bins", f.bins, "Fig. 3 histogram bins per joint (default: Freedman-Diaconis)")
      ->check(WholeNumberIn(1, 100000));
  app->add_flag("--log-density", f.log_density, "Fig. 3 density on a log scale");
  app->add_option("--zoom", f.zoom, "zoom window of Fig. 2/4: --zoom T0 T1 [s]")->expected(2);
  app->add_option("--plot-width", f.width, "figure width in pixels (default 1200)")
      ->check(WholeNumberIn(300, 8000));
}

figures::FigureOptions ToFigureOptions(const FigureArgs& f) {
  figures::FigureOptions o;
  o.bins = f.bins;
  o.log_density = f.log_density;
  o.width = f.width;
  if (!f.zoom.empty()) {
    o.zoom_from = f.zoom[0];
    o.zoom_to = f.zoom[1];
    if (!(o.zoom_to > o.zoom_from) || o.zoom_from < 0)
      throw InputError("--zoom: expected T0 T1 with 0 <= T0 < T1 in seconds");
  }
  return o;
}

int CommandPlot(const PlotArgs& a) {
  if (!a.index.empty()) {
    figures::WriteReportIndex(a.index, a.dirs, IndexSections());
    return kExitOk;
  }
  const figures::FigureOptions o = ToFigureOptions(a.figures);
  for (const auto& d : a.dirs) figures::PlotResult(d, o, a.clips, a.quiet);
  return kExitOk;
}

}  // namespace armbench
