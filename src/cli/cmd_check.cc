// SPDX-License-Identifier: MIT
// `armbench check RESULT_DIR --against GOLDEN.json`: every figure of the result outside its
// golden tolerance, one line each (path, old, new, relative change, tolerance); exit 4
// (kExitRegression) when any is; a result of another scenario, study or seed count than the
// golden file's is bad input (exit 2), not a list of differences. `--write GOLDEN.json` writes the
// golden file from the result instead (what tools/regen_golden.sh does, on purpose only).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "cli/commands.h"
#include "core/atomic_output.h"
#include "core/error.h"
#include "studies/golden.h"

namespace armbench {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json ReadResultJson(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open " + what + ": " + std::strerror(errno));
  json j = json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) throw InputError(path + ": " + what + ": invalid JSON");
  return j;
}

}  // namespace

void AddCheckOptions(CLI::App* app, CheckArgs& a) {
  app->add_option("result", a.result_dir, "results directory of a run (holds metrics.json)")
      ->required();
  auto* against = app->add_option("--against", a.against, "golden file to compare with");
  auto* write = app->add_option("--write", a.write, "write the golden file from the result");
  against->excludes(write);
  app->add_option("--about", a.about, "with --write: how the result was produced");
  app->callback([&a] {
    if (a.against.empty() && a.write.empty())
      throw CLI::ValidationError("check", "needs --against GOLDEN.json or --write GOLDEN.json");
  });
}

int CommandCheck(const CheckArgs& a) {
  const std::string metrics_path = (fs::path(a.result_dir) / "metrics.json").string();
  const json metrics = ReadResultJson(metrics_path, "result metrics");
  // The study a result belongs to is its scenario's "report" (a result always has scenario.json;
  // without it the golden file's scenario and seed count are still checked).
  const std::string scenario_path = (fs::path(a.result_dir) / "scenario.json").string();
  std::error_code ec;
  const json identity = GoldenIdentity(
      metrics,
      fs::exists(scenario_path, ec) ? ReadResultJson(scenario_path, "result scenario") : json());
  if (!a.write.empty()) {
    WriteFileAtomically(a.write, MakeGolden(metrics, a.about, identity).dump(2) + "\n");
    std::printf("wrote %s\n", a.write.c_str());
    return kExitOk;
  }
  const json golden = ReadResultJson(a.against, "golden file");
  std::vector<std::string> notes;
  std::vector<std::string> diffs;
  try {
    diffs = CheckGolden(golden, metrics, identity, &notes);
  } catch (const InputError& e) {
    throw InputError(a.against + ": " + e.what());
  }
  for (const auto& n : notes) std::printf("note: %s\n", n.c_str());
  for (const auto& d : diffs) std::printf("%s\n", d.c_str());
  const size_t pinned = golden["figures"].size() + golden["exact"].size();
  if (!diffs.empty()) {
    std::printf("%zu of %zu pinned figures outside their tolerance (%s)\n", diffs.size(), pinned,
                golden.value("tolerance_rule", std::string()).c_str());
    return kExitRegression;
  }
  std::printf("ok: %zu pinned figures within tolerance of %s\n", pinned, a.against.c_str());
  return kExitOk;
}

}  // namespace armbench
