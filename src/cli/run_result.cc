// SPDX-License-Identifier: MIT
#include "cli/run_result.h"

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "studies/ensemble_summary.h"
#include "studies/study.h"

namespace armbench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const char kExpected[] = "expected the --out directory of 'armbench run' (one run or --seeds N)";

json ReadMetrics(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", std::string("not an armbench run result; ") + kExpected);
  json j = json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object())
    throw InputError(path, "", "invalid JSON; expected a run's metrics.json");
  return j;
}

// Figures of the run's own: the tracking error and the observers `ids`.
bool OwnFigure(const std::string& path, const std::vector<std::string>& ids) {
  if (path.rfind("tracking.", 0) == 0) return true;
  for (const std::string& id : ids)
    if (path.rfind("observers." + id + ".", 0) == 0) return true;
  return false;
}

std::string Dump(const json& j) { return j.dump(); }

[[noreturn]] void NotReproduced(const RunResult& r, const std::string& field, const json& stored,
                                const json& rerun) {
  throw InputError(
      (fs::path(r.dir) / "metrics.json").string(), field,
      "the rerun from scenario.json gives " + Dump(rerun) + ", the result holds " + Dump(stored) +
          "; the model, the build or armbench changed since the result was made, so "
          "its ground truth cannot be recovered (rerun the scenario and export again)");
}

}  // namespace

RunResult LoadRunResult(const std::string& dir) {
  RunResult r;
  r.dir = dir;
  const fs::path d(dir);
  std::error_code ec;
  if (!fs::is_directory(d, ec))
    throw InputError(dir, "", std::string("not a directory; ") + kExpected);
  if (fs::exists(d / "shard.json", ec))
    throw InputError(dir, "", "a shard directory; combine the shards with 'armbench merge' first");
  if (fs::exists(d / "FAILED.txt", ec))
    throw InputError((d / "FAILED.txt").string(), "", "the run failed; there is nothing to score");
  const std::string scenario_file = (d / "scenario.json").string();
  if (!fs::exists(scenario_file, ec))
    throw InputError(scenario_file, "", std::string("missing; ") + kExpected);
  r.metrics = ReadMetrics((d / "metrics.json").string());
  r.scenario = LoadScenario(scenario_file, {}, RegisteredStudyCatalog());
  const Scenario& s = r.scenario;
  if (!s.variants.is_null() || !s.sweep.is_null())
    throw InputError(
        scenario_file, s.variants.is_null() ? "sweep" : "variants",
        "export and score read one run (or its --seeds ensemble); " +
            std::string(s.variants.is_null() ? "a sweep cell reruns alone with --set"
                                             : "use a variant's own directory DIR/<variant>/"));
  if (!s.disturbances.empty())
    throw InputError(scenario_file, "disturbances",
                     "offline scoring covers runs without disturbances (Table 2 and the generic "
                     "metrics); collision scoring needs the estimate in the run");
  if (s.ensemble) r.replicates = ExpandReplicates(s);
  return r;
}

Scenario MemberScenario(const RunResult& r, size_t k) {
  return r.scenario.ensemble ? ReplicateScenario(r.scenario, r.replicates.at(k)) : r.scenario;
}

size_t MemberCount(const RunResult& r) { return r.scenario.ensemble ? r.replicates.size() : 1; }

std::vector<std::string> ObserverIds(const Scenario& s) {
  std::vector<std::string> ids;
  for (const auto& o : s.observers) ids.push_back(o.id);
  return ids;
}

std::string ReplicateFileName(size_t k) { return "replicate_" + std::to_string(k + 1) + ".csv"; }

void CheckRerunReproduces(const RunResult& r, const std::vector<json>& rerun,
                          const std::vector<std::string>& ids) {
  if (!r.scenario.ensemble) {
    const json& now = rerun.at(0);
    if (r.metrics.value("tracking", json()) != now["tracking"])
      NotReproduced(r, "tracking", r.metrics.value("tracking", json()), now["tracking"]);
    for (const std::string& id : ids) {
      const json stored =
          r.metrics.contains("observers") ? r.metrics["observers"].value(id, json()) : json();
      if (stored != now["observers"][id])
        NotReproduced(r, "observers." + id, stored, now["observers"][id]);
    }
    return;
  }
  // An ensemble keeps its figures over replicates ("figures": mean, interval, ...).
  const json stored = r.metrics.value("figures", json::object());
  const json now = SummarizeFigures(CollectFigures(rerun));
  for (auto it = now.begin(); it != now.end(); ++it) {
    if (!OwnFigure(it.key(), ids)) continue;
    const json was = stored.contains(it.key()) ? stored[it.key()].value("mean", json()) : json();
    if (was != it.value()["mean"])
      NotReproduced(r, "figures." + it.key() + ".mean", was, it.value()["mean"]);
  }
}

}  // namespace armbench
