// SPDX-License-Identifier: MIT
#include "studies/plot_result.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/atomic_output.h"
#include "core/error.h"
#include "figures/report_page.h"
#include "figures/series.h"
#include "studies/result_tables.h"

namespace armbench::figures {
namespace {

namespace fs = std::filesystem;

// The clips a page showed are remembered beside the figures (absolute paths, one a line), so
// a later `armbench plot DIR` without --clip keeps showing them while they exist.
fs::path ClipList(const std::string& dir) { return fs::path(dir) / "figures" / "clips.txt"; }

std::vector<std::string> RememberedClips(const std::string& dir) {
  std::vector<std::string> clips;
  std::ifstream in(ClipList(dir));
  for (std::string line; std::getline(in, line);)
    if (std::error_code ec; !line.empty() && fs::is_regular_file(line, ec)) clips.push_back(line);
  return clips;
}

void RememberClips(const std::string& dir, const std::vector<std::string>& clips) {
  std::string list;
  for (const auto& c : clips) list += fs::absolute(c).lexically_normal().string() + "\n";
  WriteFileAtomically(ClipList(dir).string(), list);
}

}  // namespace

void PlotResult(const std::string& dir, const FigureOptions& options,
                const std::vector<std::string>& clips, bool quiet) {
  std::error_code ec;  // a path the system cannot look up (e.g. too long) is bad input too
  if (!fs::is_regular_file(fs::path(dir) / "metrics.json", ec))
    throw InputError(dir, "metrics.json",
                     "expected a result directory of armbench run (no metrics.json" +
                         (ec ? ": " + ec.message() : std::string()) + ")");
  const auto start = std::chrono::steady_clock::now();
  const std::vector<std::string> shown = clips.empty() ? RememberedClips(dir) : clips;
  const std::vector<Figure> figs = DrawFigures(dir, options);
  if (!shown.empty()) RememberClips(dir, shown);
  WriteReportPage(dir, shown,
                  StudyTables(ReadJson((fs::path(dir) / "metrics.json").string())));
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!quiet)
    std::fprintf(stderr, "armbench: %zu figure%s in %s/figures, report %s/report.html (%.1f s)\n",
                 figs.size(), figs.size() == 1 ? "" : "s", dir.c_str(), dir.c_str(), s);
}

}  // namespace armbench::figures
