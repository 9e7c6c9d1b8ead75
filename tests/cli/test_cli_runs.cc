// SPDX-License-Identifier: MIT
// End-to-end runs through the CLI: output contract, determinism (byte-identical series for
// the same seed, independent of --jobs), resolved scenario.json reruns exactly.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "build_info.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_support.h"

namespace armbench::test_cli_runs {
namespace {

using armbench::testing::CliResult;
using armbench::testing::ReadFile;
using armbench::testing::ReadResultFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kScenarios = std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/";

// A run writes timeseries.csv with the documented columns and one row per log.every steps,
// metrics.json, the resolved scenario.json and the figure data; scenario.json reruns to the
// same series byte for byte.
TEST(CliRun, WritesTheOutputContract) {
  ScratchDir dir;
  CliResult r = RunArmbench("run " + kScenarios + "er3_table2.json --out " + (dir / "run") +
                            " --set duration=1 --set log.every=10 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = ReadFile(dir / "run/timeseries.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.rfind("t,q1,q2,q3,q4,q5,q6,qd1,", 0), 0u) << header;
  EXPECT_THAT(header, HasSubstr(",q_meas1,"));
  EXPECT_THAT(header, HasSubstr(",tau6,ref1,"));
  EXPECT_THAT(header, HasSubstr(",ref6,linear.tau_hat1,"));
  EXPECT_THAT(header, HasSubstr(",stsmo.qd_hat6,momentum.tau_hat1,"));
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 100);  // header + 1000 steps / 10
  auto metrics = nlohmann::json::parse(ReadFile(dir / "run/metrics.json"));
  EXPECT_EQ(metrics["observers"]["stsmo"]["tau_error_rms"].size(), 6u);
  EXPECT_TRUE(metrics.contains("table2"));
  auto resolved = nlohmann::json::parse(ReadFile(dir / "run/scenario.json"));
  EXPECT_EQ(resolved["duration"], 1.0);
  EXPECT_EQ(resolved["observers"][1]["k3"],
            nlohmann::json::parse("[1800,1800,1800,1800,1800,1800]"));
  EXPECT_TRUE(resolved["provenance"].contains("mujoco_version"));
  EXPECT_TRUE(fs::exists(dir / "run/fig3_error_histograms.csv"));
  EXPECT_TRUE(fs::exists(dir / "run/fig4_velocity.csv"));
  // The resolved scenario reruns to the same numbers.
  CliResult again =
      RunArmbench("run " + (dir / "run/scenario.json") + " --out " + (dir / "rerun") + " --quiet");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(ReadFile(dir / "run/timeseries.csv"), ReadFile(dir / "rerun/timeseries.csv"));
}

// Two runs with the same seed write byte-identical timeseries.csv; seed 2 writes another.
TEST(CliRun, SameSeedGivesByteIdenticalSeries) {
  ScratchDir dir;
  const std::string args =
      "run " + kScenarios +
      "arm3_sim1.json --set duration=1 --set sensors.position.noise_std=1e-4 --quiet --out ";
  ASSERT_EQ(RunArmbench(args + (dir / "a")).exit_code, 0);
  ASSERT_EQ(RunArmbench(args + (dir / "b")).exit_code, 0);
  ASSERT_EQ(RunArmbench(args + (dir / "c") + " --set seed=2").exit_code, 0);
  const std::string a = ReadFile(dir / "a/sofpd_s/timeseries.csv");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, ReadFile(dir / "b/sofpd_s/timeseries.csv"));
  EXPECT_NE(a, ReadFile(dir / "c/sofpd_s/timeseries.csv"));
}

// --jobs 1 and --jobs 2 write the same result files, byte for byte (all but the marker file).
TEST(CliRun, ResultsDoNotDependOnJobs) {
  ScratchDir dir;
  const std::string args =
      "run " + kScenarios + "arm3_clamped.json --set duration=1 --quiet --out ";
  ASSERT_EQ(RunArmbench(args + (dir / "j1") + " --jobs 1").exit_code, 0);
  ASSERT_EQ(RunArmbench(args + (dir / "j2") + " --jobs 2").exit_code, 0);
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir / "j1")) {
    if (!e.is_regular_file()) continue;
    if (e.path().filename() == ".armbench-result") continue;  // names its process and time
    const std::string rel = fs::relative(e.path(), dir / "j1").string();
    EXPECT_EQ(ReadResultFile(e.path().string()), ReadResultFile(dir / ("j2/" + rel))) << rel;
    ++files;
  }
  EXPECT_GE(files, 5 * 2 + 2);  // per variant series + scenario, plus the summary files
}

// A study run prints the claims ledger to stdout and report.txt, and metrics.json holds its
// four claims (C1, C3, C4, S).
TEST(CliRun, PrintsTheStudyTables) {
  ScratchDir dir;
  CliResult r =
      RunArmbench("run " + kScenarios + "arm3_sim2.json --out " + (dir / "s") + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("Claims ledger"));
  EXPECT_THAT(r.out, HasSubstr("C4 ["));
  EXPECT_THAT(ReadFile(dir / "s/report.txt"), HasSubstr("C4 ["));
  auto m = nlohmann::json::parse(ReadFile(dir / "s/metrics.json"));
  EXPECT_EQ(m["report"]["claims"].size(), 4u);  // C1, C3, C4, S
}

}  // namespace
}  // namespace armbench::test_cli_runs
