#include "figures/figures.h"

#include <filesystem>

#include "figures/series.h"

namespace armbench::figures {
namespace fs = std::filesystem;

std::vector<Figure> DrawFigures(const std::string& dir, const FigureOptions& options) {
  const nlohmann::json metrics = ReadJson((fs::path(dir) / "metrics.json").string());
  FigureSet set(dir);
  if (metrics.contains("table2")) AddObserverFigures(dir, options, set);
  const nlohmann::json report = metrics.value("report", nlohmann::json::object());
  if (report.contains("runs")) AddControllerFigures(dir, options, set);
  if (report.contains("rows")) AddSweepFigures(dir, options, set);
  AddEnsembleFigures(dir, options, set);
  set.DrawAll();
  return set.figures();
}

}  // namespace armbench::figures
