// SPDX-License-Identifier: MIT
// Limits nothing used to check: a reference the control loop cannot sample, a reference outside
// a joint's range, a physics step or control period the studies cannot mean, linear-observer
// gains whose discrete error dynamics are unstable, extreme numbers in plugin parameters, a
// sweep whose combinations run different observers, and numbers past a table's fixed-point
// width. Each is one line naming the file and field (exit 2) or a clean run, never an abort.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "build_info.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"
#include "core/number_text.h"

namespace armbench::test_load_bounds {
namespace {

using armbench::testing::CliResult;
using armbench::testing::ReadFile;
using armbench::testing::RunArmbench;
using armbench::testing::ScratchDir;
using armbench::testing::WriteFile;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kEr3 = "scenarios/er3_table2.json";
const std::string kArm3 = "scenarios/arm3_sim1.json";

CliResult Validate(const std::string& scenario, const std::string& sets) {
  return RunArmbench("validate " + scenario + " " + sets);
}

// The frequency is above half the 1 kHz control rate (and its acceleration overflows): the
// run used to abort in the dynamics (SIGABRT) and leave its temporary directory behind.
TEST(LoadBounds, ReferenceFrequencyAboveNyquist) {
  CliResult r = Validate(kEr3, "--set 'reference.frequency_hz[0][0]=1e308'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("reference.frequency_hz[0][0]: expected a frequency below half the "
                               "control rate (< 500 Hz"));
}

// Each numeric reference and observer parameter at extreme values: exit 0, 2 (one line) or 3
// (a failed run), never an abort or an internal error, and nothing left behind on failure.
TEST(LoadBounds, ExtremeNumbersNeverAbort) {
  const std::vector<std::string> paths = {"reference.offset[0]", "reference.amplitude[0][0]",
                                          "reference.frequency_hz[0][0]", "reference.phase[0][0]",
                                          "observers[1].k3"};
  const std::vector<std::string> values = {"1e308", "-1e308", "5e-324",
                                           "-0",    "1e-300", "18446744073709551616"};
  for (const auto& p : paths)
    for (const auto& v : values) {
      ScratchDir dir;
      const std::string out = dir / "out";
      CliResult r = RunArmbench("run " + kEr3 + " --set duration=0.6 --no-series --out " + out +
                                " --set '" + p + "=" + v + "'");
      SCOPED_TRACE(p + "=" + v);
      EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 2 || r.exit_code == 3) << r.err;
      EXPECT_THAT(r.err, ::testing::Not(HasSubstr("internal error")));
      if (r.exit_code != 0) {
        EXPECT_FALSE(std::filesystem::exists(out)) << r.err;
      }
    }
}

// The arm would sit on its limit stop for the whole run: bad input naming the joint.
TEST(LoadBounds, ReferenceOutsideJointRange) {
  CliResult r = Validate(kEr3, "--set 'reference.offset[1]=2.3'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("reference: expected an angle inside joint 'j2' (2)'s range "
                               "[-2.35619, 2.35619] rad, got"));
  ScratchDir dir;
  nlohmann::json doc = nlohmann::json::parse(ReadFile(kEr3));
  doc["model"] = std::string(ARMBENCH_SOURCE_DIR) + "/models/er3.xml";
  doc["reference"] = {{"kind", "setpoint"}, {"q", {0, 0, 0, 0, -2.5, 0}}};
  WriteFile(dir / "x.json", doc.dump());
  r = Validate(dir / "x.json", "");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("joint 'j5' (5)'s range [-2.0944, 2.0944] rad, got -2.5 at t = 0"));
  EXPECT_EQ(Validate(kEr3, "--set 'reference.offset[1]=0.5'").exit_code, 0);
}

// A physics timestep above 0.01 s is refused at load with the field and bound; 0.01 s passes.
TEST(LoadBounds, TimestepBeyondStudies) {
  CliResult r = Validate(kArm3, "--set timestep=0.5 --set duration=2");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(": timestep: expected a physics step <= 0.01 s"));
  EXPECT_EQ(Validate(kArm3, "--set timestep=0.01").exit_code, 0);
}

// A control period (timestep x control_period_steps) above 0.01 s is refused at load with the
// field and bound; exactly 0.01 s passes.
TEST(LoadBounds, ControlPeriodBeyondStudies) {
  CliResult r = Validate(kArm3, "--set control_period_steps=20");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(": control_period_steps: expected a control period "
                               "(timestep x control_period_steps) <= 0.01 s"));
  EXPECT_EQ(Validate(kArm3, "--set control_period_steps=10").exit_code, 0);
}

// The paper's linear gains are stable at 1 kHz (|1 + Ts s_i| = 0.914, 0.883); k3 = 1e9 is not,
// and used to run to a complete-looking result whose linear observer blew up at t = 1.45 s.
TEST(LoadBounds, UnstableLinearGainsRefused) {
  CliResult r = Validate(kEr3, "--set 'observers[0].k3=1e9'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(kEr3 + ": observers[0]: linear observer: gains k1[0] = 400"));
  EXPECT_THAT(r.err, HasSubstr("k3[0] must be < "));
  r = Validate(kEr3, "--set 'observers[0].k1=1e6'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("no k3 > 0 is stable with these k1 and k2"));
  // At 5 ms the paper's gains themselves are unstable (explicit Euler needs Ts < 3.4 ms).
  r = Validate(kEr3, "--set control_period_steps=5");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("observers[0]: linear observer"));
}

// A sweep whose second combination runs no observers: the sweep summary used to index the
// missing observer (exit 1, a json type_error). Its row now shows "-" for that observer.
TEST(LoadBounds, SweepCombinationWithoutObservers) {
  ScratchDir dir;
  nlohmann::json doc = nlohmann::json::parse(ReadFile(kEr3));
  doc["model"] = std::string(ARMBENCH_SOURCE_DIR) + "/models/er3.xml";
  doc["duration"] = 0.7;
  doc["report"] = "sweep";
  doc["sweep"] = {
      {"axes",
       {{{"name", "obs"},
         {"paths", {"observers"}},
         {"values", {{{{"kind", "linear"}, {"id", "linear"}}}, nlohmann::json::array()}}}}}};
  WriteFile(dir / "sweep.json", doc.dump());
  CliResult r = RunArmbench("run " + (dir / "sweep.json") + " --out " + (dir / "out"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = ReadFile(dir / "out/summary.csv");
  EXPECT_THAT(csv, HasSubstr("linear.tau_error_max1"));
  EXPECT_THAT(r.out + ReadFile(dir / "out/report.txt"), HasSubstr(" -"));
}

// The noise study's ensemble over a sweep whose second cell has no observers (a fuzz finding:
// its mismatch note read the first observer of every cell) runs and reports, no crash.
TEST(LoadBounds, NoiseStudyCellWithoutObservers) {
  ScratchDir dir;
  const std::string sweep =
      R"(sweep={"axes":[{"name":"o","paths":["observers"],"values":[[{"kind":"linear"},)"
      R"({"kind":"stsmo"}],[]]}]})";
  CliResult r = RunArmbench(
      "run " + std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/er3_noise_study.json --set '" +
      sweep + "' --set duration=0.05 --set metrics.from=0 --quiet --out " + (dir / "out"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "out/metrics.json"));
}

// Past the fixed-point limit a table cell keeps its width in %g style, 4+ significant digits.
TEST(LoadBounds, NumbersForReading) {
  EXPECT_EQ(ReadableNumber(" %8.4f", 22.289), "  22.2890");
  EXPECT_EQ(ReadableNumber(" %8.4f", 1e308), " 1.000e+308");
  EXPECT_EQ(ReadableNumber("%7.2f%%", -9.5e9), "-9.500e+09%");
  EXPECT_EQ(ReadableNumber("%.1f", 123456.7), "123456.7");
  EXPECT_EQ(FormatForReading(2.5e7, 3), "2.500e+07");
  EXPECT_EQ(ReadableNumber("%8.4f", HUGE_VAL), "     inf");
}

}  // namespace
}  // namespace armbench::test_load_bounds
