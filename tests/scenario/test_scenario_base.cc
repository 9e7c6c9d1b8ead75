// SPDX-License-Identifier: MIT
// Scenario inheritance: a scenario naming a `base` holds only its differences, merged into the
// base by the override rule (objects key by key, null removes, anything else replaces); the
// loaded scenario, and so every result's scenario.json, is the full one. A bad `base` is one
// line of bad input naming the file and the field.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "build_info.h"
#include "cli_support.h"
#include "core/error.h"
#include "scenario/json_path.h"
#include "scenario/scenario.h"
#include "studies/study.h"

namespace armbench::test_scenario_base {
namespace {

using armbench::testing::ReadFile;
using armbench::testing::ScratchDir;
using armbench::testing::WriteFile;
using nlohmann::json;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kScenarios = std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/";

json Resolved(const std::string& file) {
  return ResolvedScenarioJson(LoadScenario(file, {}, RegisteredStudyCatalog()));
}

// A scratch copy of scenarios/ (the models stay where the scenarios name them: ../models/).
struct ScenarioDir {
  ScratchDir root;
  std::string dir = root / "scenarios";
  ScenarioDir() {
    fs::create_directories(dir);
    fs::create_directory_symlink(std::string(ARMBENCH_SOURCE_DIR) + "/models", root / "models");
    for (const auto& e : fs::directory_iterator(kScenarios)) fs::copy(e.path(), dir);
  }
  std::string Write(const std::string& name, const json& doc) const {
    WriteFile(dir + "/" + name, doc.dump(2));
    return dir + "/" + name;
  }
};

// A derived scenario resolves to exactly the base with its differences merged in: the same
// scenario the full document gives, field for field.
TEST(ScenarioBase, DerivedEqualsMergedFull) {
  ScenarioDir d;
  const json patch = {{"name", "derived"},
                      {"sensors", {{"position", {{"noise_std", 3e-4}}}}},
                      {"metrics", {{"from", 1.0}}}};
  json derived = patch;
  derived["base"] = "er3_table2.json";
  json full = json::parse(ReadFile(kScenarios + "er3_table2.json"));
  MergeJson(full, patch);
  const json a = Resolved(d.Write("derived.json", derived));
  const json b = Resolved(d.Write("full.json", full));
  EXPECT_EQ(a, b);
  EXPECT_EQ(a["sensors"]["position"]["noise_std"], 3e-4);
  EXPECT_EQ(a["sensors"]["position"]["resolution"], b["sensors"]["position"]["resolution"])
      << "an object merges key by key: the base's other sensor fields stay";
  EXPECT_FALSE(a.contains("base")) << "the resolved scenario is the full one";
}

// A base may itself be derived, and null removes a field of the base (back to its default).
TEST(ScenarioBase, ChainsAndNullRemoves) {
  ScenarioDir d;
  d.Write("mid.json", {{"base", "er3_table2.json"}, {"name", "mid"}, {"duration", 3.0}});
  const json top =
      Resolved(d.Write("top.json", {{"base", "mid.json"},
                                    {"name", "top"},
                                    {"sensors", {{"position", {{"noise_std", nullptr}}}}}}));
  EXPECT_EQ(top["duration"], 3.0);
  EXPECT_EQ(top["name"], "top");
  EXPECT_EQ(Resolved(kScenarios + "er3_table2.json")["sensors"]["position"]["noise_std"], 2e-6);
  EXPECT_EQ(top["sensors"]["position"]["noise_std"], 0.0) << "null restores the default";
  EXPECT_EQ(top["sensors"]["position"]["resolution"], 4e-7) << "the rest of the base stays";
}

// Every committed scenario that names a base loads, and none of them keeps the field.
TEST(ScenarioBase, CommittedDerivedScenariosLoad) {
  int derived = 0;
  for (const auto& e : fs::directory_iterator(kScenarios)) {
    if (!json::parse(ReadFile(e.path().string())).contains("base")) continue;
    ++derived;
    EXPECT_FALSE(Resolved(e.path().string()).contains("base")) << e.path();
  }
  EXPECT_GE(derived, 1);
}

// A bad base is bad input naming the derived file and `base`, never a crash or a loop.
TEST(ScenarioBase, BadBaseIsOneLineOfBadInput) {
  ScenarioDir d;
  d.Write("loop_a.json", {{"base", "loop_b.json"}});
  d.Write("loop_b.json", {{"base", "loop_a.json"}});
  struct Case {
    json base;
    const char* message;
  };
  for (const Case& c : {Case{42, "expected the file name of a scenario in the same directory"},
                        Case{"../scenarios/er3_table2.json", "expected the file name"},
                        Case{"missing.json", "no scenario file \"missing.json\" next to this one"},
                        Case{"loop_a.json", "levels of base scenarios (is there a cycle?)"}}) {
    const std::string file = d.Write("bad.json", {{"base", c.base}, {"name", "bad"}});
    try {
      LoadScenario(file, {}, RegisteredStudyCatalog());
      ADD_FAILURE() << c.base << " loaded";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr(": base: ")) << c.base;
      EXPECT_THAT(e.what(), HasSubstr(c.message)) << c.base;
    }
  }
}

}  // namespace
}  // namespace armbench::test_scenario_base
