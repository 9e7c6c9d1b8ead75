// SPDX-License-Identifier: MIT
// The controller paper's stability claim on the actual committed runs: with the default gains,
// unclamped torques and the paper's start (q = 0 to q_d = [pi pi pi]), every controller
// reaches |e| < 1e-3 rad on every joint within 10 s and stays there to the end of the run
// (12 s). A controller that does not is a finding to report, not a test to drop.
#include <gtest/gtest.h>
#include "build_info.h"

#include <nlohmann/json.hpp>

#include "cli_support.h"

namespace armbench::test_controller_stability {
namespace {

// scenarios/arm3_all.json: each of the 5 controllers reaches |e| < 1e-3 rad on every joint
// within 10 s and ends within it, and the study's claim S is "reproduced".
TEST(ControllerStudy, AllReachPrecisionBand) {
  armbench::testing::ScratchDir dir;
  auto r = armbench::testing::RunArmbench("run " + std::string(ARMBENCH_SOURCE_DIR) +
                                          "/scenarios/arm3_all.json --quiet --jobs 2 --out " +
                                          (dir / "all"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto m = nlohmann::json::parse(armbench::testing::ReadFile(dir / "all/metrics.json"));
  int controllers = 0;
  for (const auto& [name, run] : m["runs"].items()) {  // one variant per controller of the study
    SCOPED_TRACE(name);
    ASSERT_TRUE(run.contains("setpoint"));
    for (const auto& t : run["setpoint"]["precision_time"]) {
      ASSERT_FALSE(t.is_null()) << "never stays within 1e-3 rad";
      EXPECT_LE(t.get<double>(), 10.0);
    }
    for (const auto& e : run["setpoint"]["final_error"])
      EXPECT_LT(std::fabs(e.get<double>()), 1e-3);
    ++controllers;
  }
  EXPECT_EQ(controllers, 5);
  EXPECT_EQ(m["report"]["claims"].back()["id"], "S");
  EXPECT_EQ(m["report"]["claims"].back()["verdict"], "reproduced");
}

}  // namespace
}  // namespace armbench::test_controller_stability
