// Regression: the committed scenarios' metrics are pinned in results/golden/. A figure that
// moves beyond its tolerance fails the test with its path, old and new value. Runs are
// deterministic on one machine, so the tolerance is 1e-9 relative (1e-12 absolute near zero);
// loosen only with evidence from another machine, stated here.
//
// Regenerate on purpose (and say why, with old and new numbers, in the change):
//   tools/regen_golden.sh        (= ARMBENCH_UPDATE_GOLDEN=1 build/tests/test_golden)
#include <gtest/gtest.h>
#include "build_info.h"

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "cli_support.h"

namespace armbench {
namespace {

using armbench::testing::ReadFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using armbench::testing::WriteFile;
using nlohmann::json;

constexpr double kRelTol = 1e-9;
constexpr double kAbsTol = 1e-12;

void Compare(const json& old_v, const json& new_v, const std::string& path,
             std::vector<std::string>& diffs) {
  if (old_v.is_number() && new_v.is_number()) {
    const double a = old_v.get<double>(), b = new_v.get<double>();
    if (std::fabs(a - b) > std::max(kAbsTol, kRelTol * std::max(std::fabs(a), std::fabs(b))))
      diffs.push_back(path + ": old " + old_v.dump() + ", new " + new_v.dump());
    return;
  }
  if (old_v.type() != new_v.type()) {
    diffs.push_back(path + ": old " + old_v.dump().substr(0, 80) + ", new " +
                    new_v.dump().substr(0, 80));
    return;
  }
  if (old_v.is_object()) {
    for (auto it = old_v.begin(); it != old_v.end(); ++it) {
      if (!new_v.contains(it.key()))
        diffs.push_back(path + "." + it.key() + ": missing in the new run");
      else
        Compare(it.value(), new_v[it.key()], path + "." + it.key(), diffs);
    }
    for (auto it = new_v.begin(); it != new_v.end(); ++it)
      if (!old_v.contains(it.key()))
        diffs.push_back(path + "." + it.key() + ": new field, not in the golden file");
  } else if (old_v.is_array()) {
    if (old_v.size() != new_v.size()) {
      diffs.push_back(path + ": old length " + std::to_string(old_v.size()) + ", new " +
                      std::to_string(new_v.size()));
      return;
    }
    for (size_t i = 0; i < old_v.size(); ++i)
      Compare(old_v[i], new_v[i], path + "[" + std::to_string(i) + "]", diffs);
  } else if (old_v != new_v) {
    diffs.push_back(path + ": old " + old_v.dump() + ", new " + new_v.dump());
  }
}

json RunForMetrics(const std::vector<std::string>& scenarios) {
  ScratchDir dir;
  json all = json::object();
  for (const auto& name : scenarios) {
    const std::string out = dir / name;
    auto r = RunArmbench("run " + std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/" + name +
                         ".json --out " + out + " --quiet --jobs 2");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    all[name] = json::parse(ReadFile(out + "/metrics.json"));
    all[name].erase("invocation");  // how the result was made and the units: not figures
    all[name].erase("units");
  }
  return all;
}

void CheckGolden(const std::string& golden_name, const std::vector<std::string>& scenarios) {
  const std::string path = std::string(ARMBENCH_SOURCE_DIR) + "/results/golden/" + golden_name;
  json fresh = RunForMetrics(scenarios);
  if (std::getenv("ARMBENCH_UPDATE_GOLDEN")) {
    WriteFile(path, fresh.dump(2) + "\n");
    std::printf("wrote %s\n", path.c_str());
    return;
  }
  const std::string text = ReadFile(path);
  ASSERT_FALSE(text.empty()) << path << " is missing; create it with tools/regen_golden.sh";
  std::vector<std::string> diffs;
  Compare(json::parse(text), fresh, golden_name, diffs);
  std::string report;
  for (size_t i = 0; i < diffs.size() && i < 40; ++i) report += "  " + diffs[i] + "\n";
  EXPECT_TRUE(diffs.empty()) << diffs.size() << " figures moved beyond " << kRelTol
                             << " relative:\n"
                             << report;
}

TEST(Golden, ObserverStudyTable2) { CheckGolden("er3_table2.json", {"er3_table2"}); }

TEST(Golden, ControllerStudySimulations) {
  CheckGolden("arm3_sims.json",
              {"arm3_sim1", "arm3_sim2", "arm3_sim3", "arm3_sim4", "arm3_clamped"});
}

}  // namespace
}  // namespace armbench
