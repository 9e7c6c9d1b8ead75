// SPDX-License-Identifier: MIT
// armbench calibrate (calibration/fit.h, vector_fit.h): the fits find the noise levels (one, or
// one per joint) they were generated from, and bad input (unknown or non-numeric parameter or
// statistic, a target of the wrong length, more unknowns than targets, a bracket that misses a
// target) is one line, exit 2, nothing written. Also metrics.exclude_after_torque_steps /
// metrics.torque_lag.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "cli_support.h"
#include "core/error.h"
#include "scenario/scenario.h"
#include "studies/observer/calibration/fit.h"
#include "studies/observer/calibration/probe.h"
#include "studies/observer/calibration/vector_fit.h"
#include "studies/study.h"

namespace armbench::test_calibration {
namespace {

const std::string kTable2 = std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/er3_table2.json";
const std::vector<std::string> kShort = {"duration=1.5"};  // a small case: 1.5 s, 1 s scored
const char* kNoise = "sensors.position.noise_std";
const char* kRms = "observers.linear.tau_error_rms";

double RmsAt(const Scenario& s, double noise, std::uint64_t seed) {
  return calibration::Statistic(
      calibration::ProbeMetrics(calibration::ProbeScenario(s, kNoise, noise, seed)), kRms, "test");
}

// Fitting the angle noise to a target RMS made at a known noise (same seed) returns that noise
// within the search's tolerance (2e-3 in log) in under 20 runs.
TEST(Calibration, FindsKnownNoiseLevel) {
  const Scenario s = LoadScenario(kTable2, kShort, RegisteredStudyCatalog());
  const double known = 3e-4;
  calibration::FitSpec spec;
  spec.parameter = kNoise;
  spec.statistic = kRms;
  spec.target = RmsAt(s, known, 1);  // the target: a run at the known noise, seed 1
  spec.low = 1e-5;
  spec.high = 3e-3;
  spec.seeds = 1;
  spec.first_seed = 1;
  const calibration::FitResult fit = calibration::FitParameter(s, spec);
  ASSERT_EQ(fit.seeds.size(), 1u);
  // Same seed, same run: the root is the known value, to the search's tolerance (1e-3 in log).
  EXPECT_NEAR(std::log(fit.value), std::log(known), 2e-3) << fit.value;
  EXPECT_NEAR(fit.seeds[0].statistic, spec.target, 1e-2 * spec.target);
  EXPECT_LT(fit.seeds[0].runs, 20);
}

// Fitted per seed to a 3-seed mean target, the fit is within 5 % of the known noise and its
// prediction interval covers it.
TEST(Calibration, IntervalCoversKnownValue) {
  const Scenario s = LoadScenario(kTable2, kShort, RegisteredStudyCatalog());
  const double known = 3e-4;
  calibration::FitSpec spec;
  spec.parameter = kNoise;
  spec.statistic = kRms;
  // Target: the mean over seeds 1..3 at the known noise; fitted on the same seeds one by one.
  spec.target = (RmsAt(s, known, 1) + RmsAt(s, known, 2) + RmsAt(s, known, 3)) / 3;
  spec.low = 1e-5;
  spec.high = 3e-3;
  spec.seeds = 3;
  spec.jobs = 2;
  const calibration::FitResult fit = calibration::FitParameter(s, spec);
  ASSERT_TRUE(fit.log_prediction.defined);
  EXPECT_LE(std::exp(fit.log_prediction.low), known);
  EXPECT_GE(std::exp(fit.log_prediction.high), known);
  EXPECT_NEAR(fit.value / known, 1.0, 0.05);
}

// A bracket that does not contain the target, or a parameter path that does not exist, is bad
// input (InputError), not a fit at the bracket's edge.
TEST(Calibration, BracketMissingTargetBadInput) {
  const Scenario s = LoadScenario(kTable2, kShort, RegisteredStudyCatalog());
  calibration::FitSpec spec;
  spec.parameter = kNoise;
  spec.statistic = kRms;
  spec.target = RmsAt(s, 1e-3, 1);
  spec.low = 1e-6;
  spec.high = 1e-5;  // far below the noise that gives the target
  spec.seeds = 1;
  try {
    calibration::FitParameter(s, spec);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not contain the target"), std::string::npos)
        << e.what();
  }
  spec.low = 1e-5;
  spec.parameter = "sensors.position.noise";
  EXPECT_THROW(calibration::FitParameter(s, spec), InputError);
}

// `armbench calibrate` with a bad parameter, bracket, statistic or target prints one line and
// exits 2, before any progress line, leaving no output or temporary file; a statistic the runs
// lack names the scenario file.
TEST(CalibrationCli, BadInputOneLineExit2) {
  testing::ScratchDir dir;
  const std::string out = dir / "cal";
  for (const char* args : {"--parameter sensors.position.nois", "--bracket 1e-3,1e-6",
                           "--statistic observers.nobody.tau_error_rms --target 1",
                           "--bracket 1e-6,1e-5 --seeds 1 --table-seeds 0", "--target lots"}) {
    // Without --quiet: no progress line may come before the error.
    const auto r = testing::RunArmbench("calibrate " + kTable2 + " --set duration=1 " + args +
                                        " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
    EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << args;  // no temporaries left
  }
  // A statistic the runs do not produce names the scenario file it was looked for in.
  const auto r = testing::RunArmbench("calibrate " + kTable2 +
                                      " --set duration=1 --statistic observers.linear.nothing "
                                      "--target 1 --seeds 1 --table-seeds 0 --out " +
                                      out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err, "armbench: " + kTable2 +
                       ": --statistic observers.linear.nothing: no figure "
                       "'observers.linear.nothing' in the run's metrics.json\n");
  EXPECT_FALSE(std::filesystem::exists(out));
}

// Six unknowns (an angle noise per joint) fitted to six targets (the linear observer's
// per-joint RMS of a run at known, unequal levels, same seed): the least-squares fit recovers
// every level, though each joint's error also moves with the others' noise.
TEST(VectorCalibration, FindsPerJointLevels) {
  const Scenario s = LoadScenario(kTable2, kShort, RegisteredStudyCatalog());
  const std::vector<double> known = {2e-4, 5e-4, 1e-4, 3e-4, 8e-4, 4e-4};
  calibration::VectorFitSpec spec;
  spec.unknowns = calibration::ExpandUnknowns(s, {std::string(kNoise) + "[]"});
  ASSERT_EQ(spec.unknowns.size(), 6u);
  spec.statistic = kRms;
  spec.per_entry = true;
  const nlohmann::json m = calibration::ProbeMetrics(
      calibration::ProbeScenario(s, calibration::SettingsAt(spec.unknowns, known), 1));
  for (const auto& v : m["observers"]["linear"]["tau_error_rms"]) spec.target.push_back(v);
  spec.low = 1e-5;
  spec.high = 3e-3;
  spec.seeds = 1;
  const calibration::VectorFitResult fit = calibration::FitVector(s, spec);
  ASSERT_EQ(fit.value.size(), 6u);
  for (size_t k = 0; k < 6; ++k)
    EXPECT_NEAR(std::log(fit.value[k] / known[k]), 0.0, 0.02) << "joint " << k + 1;
  // The measured sensitivity: each joint's error grows with its own joint's noise.
  for (int i = 0; i < 6; ++i) EXPECT_GT(fit.sensitivity(i, i), 0.0) << i;
}

// Six unknowns for one target, a non-numeric field or a per-joint [] on a scalar field is bad
// input (InputError).
TEST(VectorCalibration, MoreUnknownsThanTargets) {
  const Scenario s = LoadScenario(kTable2, kShort, RegisteredStudyCatalog());
  calibration::VectorFitSpec spec;
  spec.unknowns = calibration::ExpandUnknowns(s, {std::string(kNoise) + "[]"});
  spec.statistic = kRms;
  spec.target = {3.6};  // the mean over joints: one target for six unknowns
  spec.low = 1e-5;
  spec.high = 3e-3;
  EXPECT_THROW(calibration::FitVector(s, spec), InputError);
  EXPECT_THROW(calibration::ExpandUnknowns(s, {"description"}), InputError);
  EXPECT_THROW(calibration::ExpandUnknowns(s, {"duration[]"}), InputError);  // not per-joint
}

// Per-joint calibrate with a wrong count of targets or unknowns, a non-numeric field or target,
// or a bracket missing the target prints one line naming the problem, exits 2, writes nothing.
TEST(VectorCalibrationCli, BadInputOneLineExit2) {
  testing::ScratchDir dir;
  const std::string out = dir / "cal";
  const std::string per_joint = " --parameter 'sensors.position.noise_std[]' --statistic 'rms[]'";
  const std::pair<std::string, std::string> cases[] = {
      {per_joint + " --target 1,2,3", "expected 6 values (one per joint of the model's 6)"},
      {" --parameter description[] --statistic 'rms[]'", "expected a numeric field"},
      {" --parameter sensors.position.noise_std --parameter sensors.position.resolution",
       "2 unknowns for 1 targets"},
      {" --parameter 'sensors.position.noise_std[]'", "6 unknowns for 1 targets"},
      {per_joint + " --target 1,x,3,4,5,6", "expected 'paper', a number or NUMBER,NUMBER"},
      {per_joint + " --bracket 1e-6,1e-5 --seeds 1 --table-seeds 0", "does not contain target 1"},
      {" --statistic 'observers.linear.tau_error_rms[]' --target 1,2", "2 values given for the 6"},
  };
  for (const auto& [args, expected] : cases) {
    const auto r =
        testing::RunArmbench("calibrate " + kTable2 + " --set duration=1" + args + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << args << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
    EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << args;
  }
}

// metrics.exclude_after_torque_steps and metrics.torque_lag change the observer scores (lower
// max, other RMS) but not the run; at their defaults metrics.json does not mention them.
TEST(MetricsOptions, ExclusionAndLagScoreOnly) {
  const Scenario s = LoadScenario(kTable2, {"duration=3"}, RegisteredStudyCatalog());
  const auto base = calibration::ProbeMetrics(s);
  const auto excluded = calibration::ProbeMetrics(
      LoadScenario(kTable2, {"duration=3", "metrics.exclude_after_torque_steps=0.05"},
                   RegisteredStudyCatalog()));
  const auto lag0 = calibration::ProbeMetrics(
      LoadScenario(kTable2, {"duration=3", "metrics.torque_lag=0"}, RegisteredStudyCatalog()));
  EXPECT_FALSE(base.contains("torque_lag"));  // defaults leave metrics.json as it was
  EXPECT_FALSE(base.contains("exclude_after_torque_steps"));
  EXPECT_EQ(lag0["torque_lag"], 0);
  EXPECT_EQ(excluded["tracking"], base["tracking"]);  // the same run
  const double max_all = base["observers"]["linear"]["tau_error_max"][0];
  const double max_excl = excluded["observers"]["linear"]["tau_error_max"][0];
  EXPECT_LT(max_excl, max_all);  // the max sits right after a friction torque step
  EXPECT_NE(lag0["observers"]["linear"]["tau_error_rms"],
            base["observers"]["linear"]["tau_error_rms"]);
}

}  // namespace
}  // namespace armbench::test_calibration
