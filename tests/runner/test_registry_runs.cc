// SPDX-License-Identifier: MIT
// Every registered plugin runs a short scenario (as mujoco_mpc steps every task): every
// controller on the 3-DOF arm, every observer riding on the ER3, every reference kind.
#include <gtest/gtest.h>
#include "build_info.h"

#include <cmath>

#include "controllers/registry.h"
#include "observers/registry.h"
#include "plugin_host/catalog.h"
#include "references/reference.h"
#include "runner/runner.h"
#include "studies/study.h"

namespace armbench::test_registry_runs {
namespace {

using nlohmann::json;
const std::string kFile = std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/inline_test.json";

bool AllFinite(const Record& r) {
  for (double x : r.data)
    if (!std::isfinite(x)) return false;
  return true;
}

// Each registry is sorted with unique names, an unknown name finds nullptr, and the names in
// messages are the registry's, in its order.
TEST(Registry, SortedUniqueAndUnknownIsNull) {
  auto check = [](const auto& table) {
    for (size_t i = 1; i < table.size(); ++i)
      EXPECT_LT(std::string(table[i - 1].name), std::string(table[i].name));
  };
  check(ControllerRegistry());
  check(ObserverRegistry());
  check(ReferenceRegistry());
  EXPECT_EQ(FindController("nope"), nullptr);
  EXPECT_EQ(FindObserver("nope"), nullptr);
  EXPECT_EQ(FindReference("nope"), nullptr);
  // The names in messages are the table's, in its order (no list kept by hand).
  std::string names;
  for (const auto& info : ObserverRegistry())
    names += (names.empty() ? "" : ", ") + std::string(info.name);
  EXPECT_EQ(ObserverNames(), names);
  EXPECT_EQ(PluginCatalog::Builtins()->ObserverNames(), names);
}

// Every registered controller runs 1 s on arm3 to finite numbers and ends with an error below
// 0.25 rad (half the 0.5 rad setpoint) on every joint.
TEST(Registry, ControllersMoveToSetpoint) {
  for (const auto& info : ControllerRegistry()) {
    SCOPED_TRACE(info.name);
    json doc = json::parse(R"({"model": "../models/arm3.xml", "duration": 1.0,
      "reference": {"kind": "setpoint", "q": [0.5, 0.5, 0.5]}})");
    doc["controller"] = {{"kind", info.name}};
    PreparedRun run = PrepareRun(ParseScenario(doc, kFile, RegisteredStudyCatalog()));
    RunOutput out = ExecuteRun(run);
    ASSERT_TRUE(AllFinite(out.record));
    const auto& L = out.record.layout;
    for (int j = 0; j < 3; ++j)
      EXPECT_LT(std::fabs(out.record.At(out.record.rows - 1, L.e + j)), 0.5 * 0.5)
          << "joint " << j + 1;
  }
}

// Every registered observer runs on the ER3 to finite numbers and tracks the applied torque:
// RMS error below 0.3 of the torque's RMS over the second half second.
TEST(Registry, ObserversTrackTheTorque) {
  json doc = json::parse(
      R"({"model": "../models/er3.xml", "duration": 1.0, "initial": {"on_reference": true},
    "reference": {"kind": "sinusoid", "offset": [0, 0.2, 0.3, 0, 0.6, 0],
      "amplitude": [[0.2], [0.2], [0.2], [0.2], [0.2], [0.2]],
      "frequency_hz": [[0.5], [0.5], [0.5], [0.5], [0.5], [0.5]], "phase": [[0], [0], [0], [0], [0], [0]]},
    "controller": {"kind": "pd_gravity", "kp": [800, 800, 400, 100, 100, 40], "kd": [40, 40, 20, 5, 5, 2]}})");
  doc["observers"] = json::array();
  for (const auto& info : ObserverRegistry()) doc["observers"].push_back({{"kind", info.name}});
  PreparedRun run = PrepareRun(ParseScenario(doc, kFile, RegisteredStudyCatalog()));
  RunOutput out = ExecuteRun(run);
  ASSERT_TRUE(AllFinite(out.record));
  const auto& L = out.record.layout;
  for (size_t i = 0; i < ObserverRegistry().size(); ++i) {
    SCOPED_TRACE(ObserverRegistry()[i].name);
    double err = 0, scale = 0;  // RMS over the second half second, all joints
    for (long k = 500; k < out.record.rows; ++k)
      for (int j = 0; j < 6; ++j) {
        const double e = out.record.At(k, L.tau_hat[i] + j) - out.record.At(k, L.tau + j);
        err += e * e;
        scale += out.record.At(k, L.tau + j) * out.record.At(k, L.tau + j);
      }
    EXPECT_GT(scale, 0.0);
    // A zero estimate would give a ratio of 1: every observer estimates the torque.
    EXPECT_LT(std::sqrt(err / scale), 0.3) << std::sqrt(err / scale);
  }
}

}  // namespace
}  // namespace armbench::test_registry_runs
