// SPDX-License-Identifier: MIT
// sensors.position.noise_std and resolution per joint: one scalar is every joint (the run bit
// for bit as before, written back as that scalar), an array gives each joint its own, and an
// array of another length than the arm's joints is one line naming the field and both counts.
#include <gtest/gtest.h>

#include <string>

#include "build_info.h"
#include "core/error.h"
#include "scenario/scenario.h"
#include "studies/observer/calibration/probe.h"
#include "studies/study.h"

namespace armbench::test_per_joint_sensor {
namespace {

const std::string kTable2 = std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/er3_table2.json";

nlohmann::json MetricsOf(const std::vector<std::string>& sets) {
  std::vector<std::string> all = {"duration=1"};
  all.insert(all.end(), sets.begin(), sets.end());
  return calibration::ProbeMetrics(LoadScenario(kTable2, all, RegisteredStudyCatalog()));
}

// A scalar and the array of that value on every joint are the same sensor, draw for draw.
TEST(PerJointSensor, AScalarIsEveryJointBitForBit) {
  const auto scalar = MetricsOf({"sensors.position.noise_std=3e-4"});
  const auto array = MetricsOf({"sensors.position.noise_std=[3e-4,3e-4,3e-4,3e-4,3e-4,3e-4]",
                                "sensors.position.resolution=[4e-7,4e-7,4e-7,4e-7,4e-7,4e-7]"});
  EXPECT_EQ(scalar["observers"], array["observers"]);
  EXPECT_EQ(scalar["tracking"], array["tracking"]);
  // ... and it is written back as the scalar it was (existing scenario.json files unchanged).
  const nlohmann::json resolved = ResolvedScenarioJson(
      LoadScenario(kTable2, {"sensors.position.noise_std=[3e-4,3e-4,3e-4,3e-4,3e-4,3e-4]"},
                   RegisteredStudyCatalog()));
  EXPECT_EQ(resolved["sensors"]["position"]["noise_std"], 3e-4);
  EXPECT_EQ(resolved["sensors"]["position"]["resolution"], 4e-7);
}

// Each joint its own level: a noisier joint 5 raises joint 5's observer error and leaves
// joint 1's where the same level on joint 5 would (its deviates do not depend on joint 5's).
TEST(PerJointSensor, EachJointItsOwnLevel) {
  const auto same = MetricsOf({"sensors.position.noise_std=3e-4"});
  const auto noisy5 = MetricsOf({"sensors.position.noise_std=[3e-4,3e-4,3e-4,3e-4,1e-3,3e-4]"});
  const double rms5 = same["observers"]["linear"]["tau_error_rms"][4];
  const double rms5_noisy = noisy5["observers"]["linear"]["tau_error_rms"][4];
  EXPECT_GT(rms5_noisy, 1.5 * rms5);
  const double rms1 = same["observers"]["linear"]["tau_error_rms"][0];
  const double rms1_noisy = noisy5["observers"]["linear"]["tau_error_rms"][0];
  EXPECT_NEAR(rms1_noisy / rms1, 1.0, 0.2);  // coupled through M(q), but only a little
  const nlohmann::json resolved = ResolvedScenarioJson(
      LoadScenario(kTable2, {"sensors.position.noise_std=[3e-4,3e-4,3e-4,3e-4,1e-3,3e-4]"},
                   RegisteredStudyCatalog()));
  EXPECT_EQ(resolved["sensors"]["position"]["noise_std"][4], 1e-3);
}

// A per-joint noise_std or resolution array of the wrong length is one line naming the
// override, the field and the joint count; a negative entry is refused too.
TEST(PerJointSensor, AnArrayOfAnotherLengthIsOneLine) {
  for (const char* field : {"noise_std", "resolution"}) {
    try {
      LoadScenario(kTable2, {std::string("sensors.position.") + field + "=[1e-4,1e-4,1e-4]"},
                   RegisteredStudyCatalog());
      FAIL() << field;
    } catch (const InputError& e) {
      // The override that gave it, the field, the expected length (the arm's joint count).
      EXPECT_EQ(std::string(e.what()), std::string("--set sensors.position.") + field +
                                           "=[1e-4,1e-4,1e-4]: sensors.position." + field +
                                           ": expected 6 values (one per joint) or one scalar, "
                                           "got 3");
    }
  }
  EXPECT_THROW(LoadScenario(kTable2, {"sensors.position.noise_std=[1e-4,1e-4,1e-4,-1,1e-4,1e-4]"},
                            RegisteredStudyCatalog()),
               InputError);
}

}  // namespace
}  // namespace armbench::test_per_joint_sensor
