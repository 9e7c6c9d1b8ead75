#include "studies/plot_result.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "core/error.h"
#include "figures/report_page.h"

namespace armbench::figures {

void PlotResult(const std::string& dir, const FigureOptions& options,
                const std::vector<std::string>& clips, bool quiet) {
  namespace fs = std::filesystem;
  if (!fs::is_regular_file(fs::path(dir) / "metrics.json"))
    throw InputError(dir, "metrics.json",
                     "expected a result directory of armbench run (no metrics.json)");
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Figure> figs = DrawFigures(dir, options);
  WriteReportPage(dir, clips);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!quiet)
    std::fprintf(stderr, "armbench: %zu figure%s in %s/figures, report %s/report.html (%.1f s)\n",
                 figs.size(), figs.size() == 1 ? "" : "s", dir.c_str(), dir.c_str(), s);
}

}  // namespace armbench::figures
