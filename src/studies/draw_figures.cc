// SPDX-License-Identifier: MIT
#include "studies/draw_figures.h"

#include <filesystem>

#include "figures/series.h"
#include "studies/study.h"

namespace armbench::figures {
namespace fs = std::filesystem;

std::vector<Figure> DrawFigures(const std::string& dir, const FigureOptions& options) {
  const nlohmann::json metrics = ReadJson((fs::path(dir) / "metrics.json").string());
  FigureSet set(dir);
  for (const StudyInfo& study : StudyRegistry())
    if (study.figures) study.figures(dir, metrics, options, set);
  // The ensemble figure shows the headline metrics of the result's study (scenario.json report).
  const fs::path scenario = fs::path(dir) / "scenario.json";
  std::error_code ec;
  const StudyInfo* study =
      fs::exists(scenario, ec) ? FindStudy(ReadJson(scenario.string()).value("report", "")) : nullptr;
  AddEnsembleFigures(dir, options, set, study ? study->headline : std::vector<std::string>{});
  set.DrawAll();
  set.Commit();
  return set.figures();
}

}  // namespace armbench::figures
