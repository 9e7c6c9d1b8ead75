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
  AddEnsembleFigures(dir, options, set);
  set.DrawAll();
  return set.figures();
}

}  // namespace armbench::figures
