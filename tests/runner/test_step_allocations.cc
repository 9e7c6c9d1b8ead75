// SPDX-License-Identifier: MIT
// The per-step path allocates nothing: no malloc between two physics steps of a run, for every
// registered controller and with every observer riding on the run (plant friction, sensor
// model, reference, controller, observers, recording, divergence checks included).
#include <gtest/gtest.h>
#include "build_info.h"

#include "controllers/registry.h"
#include "malloc_counter.h"
#include "observers/registry.h"
#include "plugin_host/catalog.h"
#include "runner/runner.h"
#include "studies/study.h"

namespace armbench::test_step_allocations {
namespace {

using nlohmann::json;
const std::string kFile = std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/inline_test.json";

// Mallocs during steps 3 .. end (the first steps may warm lazily-initialised libraries).
long MallocsDuringSteps(const json& doc,
                        std::shared_ptr<const StudyCatalog> catalog = RegisteredStudyCatalog()) {
  PreparedRun run = PrepareRun(ParseScenario(doc, kFile, std::move(catalog)));
  long step = 0, total = 0;
  ExecuteRun(run, [&](const mjModel*, mjData*) {
    g_count_mallocs = false;
    if (step >= 3) total += g_mallocs.load();
    g_mallocs = 0;
    ++step;
    g_count_mallocs = true;
  });
  g_count_mallocs = false;
  return total;
}

// No registered controller allocates during the steps of a noisy, quantised arm3 run.
TEST(StepAllocations, EveryControllerOnArm3) {
  for (const auto& info : ControllerRegistry()) {
    json doc = json::parse(R"({"model": "../models/arm3.xml", "duration": 0.2,
      "sensors": {"position": {"noise_std": 1e-4, "resolution": 1e-6}},
      "plant": {"friction": {"coulomb": 1, "viscous": 0.5, "offset": 0.1}},
      "reference": {"kind": "setpoint", "q": [1, 1, 1]}})");
    doc["controller"] = {{"kind", info.name}};
    EXPECT_EQ(MallocsDuringSteps(doc), 0) << info.name;
  }
}

// No registered observer, nor momentum on the commanded torque, allocates during the steps of
// an ER3 run.
TEST(StepAllocations, EveryObserverOnEr3) {
  json doc = json::parse(
      R"({"model": "../models/er3.xml", "duration": 0.2, "initial": {"on_reference": true},
    "sensors": {"position": {"noise_std": 1e-5, "resolution": 4e-7}},
    "plant": {"friction": {"coulomb": 2, "viscous": 1, "offset": 0.1}},
    "reference": {"kind": "sinusoid", "offset": 0.2, "amplitude": [[0.2], [0.2], [0.2], [0.2], [0.2], [0.2]],
      "frequency_hz": [[0.5], [0.5], [0.5], [0.5], [0.5], [0.5]], "phase": [[0], [1], [2], [3], [4], [5]]},
    "controller": {"kind": "pd_gravity", "kp": [800, 800, 400, 100, 100, 40], "kd": [40, 40, 20, 5, 5, 2]}})");
  doc["observers"] = json::array();
  for (const auto& info : ObserverRegistry()) doc["observers"].push_back({{"kind", info.name}});
  doc["observers"].push_back({{"kind", "momentum"}, {"id", "momentum_cmd"}, {"use_tau_cmd", true}});
  EXPECT_EQ(MallocsDuringSteps(doc), 0);
}

// Every disturbance kind on the ER3: joint torques, a wrench at a site (mj_applyFT), random
// impacts and an obstacle the flange runs into (the contact part of the ground truth).
TEST(StepAllocations, EveryDisturbanceKindOnEr3) {
  json doc = json::parse(
      R"({"model": "../models/er3.xml", "duration": 0.3, "initial": {"on_reference": true},
    "reference": {"kind": "sinusoid", "offset": 0.2, "amplitude": [[0.2], [0.2], [0.2], [0.2], [0.2], [0.2]],
      "frequency_hz": [[0.5], [0.5], [0.5], [0.5], [0.5], [0.5]], "phase": [[0], [1], [2], [3], [4], [5]]},
    "controller": {"kind": "pd_gravity", "kp": [800, 800, 400, 100, 100, 40], "kd": [40, 40, 20, 5, 5, 2]},
    "observers": [{"kind": "linear"}, {"kind": "momentum", "use_tau_cmd": true}],
    "disturbances": [
      {"kind": "joint_torque", "shape": "half_sine", "joint": "j2", "start": 0.05, "duration": 0.1, "amplitude": 5},
      {"kind": "joint_torque", "shape": "sinusoid", "joint": "j4", "start": 0.0, "amplitude": 1, "frequency": 3},
      {"kind": "wrench", "site": "flange", "shape": "pulse", "start": 0.1, "duration": 0.1, "force": [5, 0, 0], "amplitude": 1},
      {"kind": "impacts", "count": 2, "duration": 0.02, "amplitude": 3, "from": 0.0},
      {"kind": "obstacle", "geom": "sphere", "pos": [0.45, -0.02, 0.64], "size": [0.05]}]})");
  EXPECT_EQ(MallocsDuringSteps(doc), 0);
}

// Kinds loaded from libraries (the examples, through the C ABI and its dynamics callbacks)
// allocate nothing per step either.
TEST(StepAllocations, PluginObserverAndControllerOnEr3) {
  const std::string dir = ARMBENCH_TEST_PLUGIN_DIR;
  auto catalog = std::make_shared<StudyCatalog>(*RegisteredStudyCatalog());
  catalog->plugins = PluginCatalog::WithLibraries(
      PluginCatalog::Builtins(), {dir + "/libexample_c_linear.so", dir + "/libexample_my_pd.so"},
      {"test", "test"});
  json doc = json::parse(
      R"({"model": "../models/er3.xml", "duration": 0.2, "initial": {"on_reference": true},
    "reference": {"kind": "sinusoid", "offset": 0.2, "amplitude": [[0.2], [0.2], [0.2], [0.2], [0.2], [0.2]],
      "frequency_hz": [[0.5], [0.5], [0.5], [0.5], [0.5], [0.5]], "phase": [[0], [1], [2], [3], [4], [5]]},
    "controller": {"kind": "my_pd"}, "observers": [{"kind": "c_linear"}]})");
  EXPECT_EQ(MallocsDuringSteps(doc, catalog), 0);
}

// The allocation counter counts an allocation made while counting (the tests above are not
// vacuous).
TEST(StepAllocations, CounterSeesAllocations) {  // the test above is not vacuous
  std::vector<double>* volatile escaped;  // volatile: clang may elide an unobserved new/delete
  g_mallocs = 0;
  g_count_mallocs = true;
  escaped = new std::vector<double>(100);
  g_count_mallocs = false;
  delete escaped;
  EXPECT_GE(g_mallocs.load(), 1);
}

}  // namespace
}  // namespace armbench::test_step_allocations
