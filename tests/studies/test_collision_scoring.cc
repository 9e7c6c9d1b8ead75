// SPDX-License-Identifier: MIT
// Collision scoring as the field scores it, on a 2-link planar arm whose model the observers
// know exactly (no friction, no noise unless a test adds it): event windows on the row grid,
// the error over the union of event rows, detection only on a joint the event acts on,
// thresholds never taken from the scored run, a monotone operating curve, and a synthetic
// estimate whose delay and false-alarm rate are computed by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <vector>

#include "cli_support.h"
#include "runner/batch.h"
#include "runner/metrics.h"
#include "runner/runner.h"
#include "scenario/scenario.h"
#include "studies/collision/collision_free_runs.h"
#include "studies/collision/collision_metrics.h"
#include "studies/study.h"

namespace armbench::test_collision_scoring {
namespace {

using armbench::testing::ScratchDir;
using armbench::testing::WriteFile;
using nlohmann::json;

// Two links in the vertical plane, hinges about y (joint 1 at the base, joint 2 at 0.3 m).
const char* kArmXml = R"(<mujoco model="arm2">
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <default><geom contype="0" conaffinity="0"/></default>
  <worldbody>
    <body name="link1">
      <joint name="j1" type="hinge" axis="0 1 0" armature="0.01"/>
      <inertial pos="0 0 -0.15" mass="1" diaginertia="0.002 0.002 0.002"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.3" size="0.02" mass="0"/>
      <body name="link2" pos="0 0 -0.3">
        <joint name="j2" type="hinge" axis="0 1 0" armature="0.01"/>
        <inertial pos="0 0 -0.15" mass="0.5" diaginertia="0.001 0.001 0.001"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.3" size="0.02" mass="0"/>
      </body>
    </body>
  </worldbody>
  <actuator><motor joint="j1"/><motor joint="j2"/></actuator>
</mujoco>)";

struct Arm {
  ScratchDir dir;
  std::string file;
  Arm() {
    WriteFile(dir / "arm2.xml", kArmXml);
    file = dir / "s.json";
  }
  // Holds q = (0.5, 0.3) rad with PD + gravity; the momentum observer told tau_cmd.
  json Doc(double duration) const {
    return json{{"model", "arm2.xml"},
                {"duration", duration},
                {"initial", {{"q", {0.5, 0.3}}}},
                {"reference", {{"kind", "setpoint"}, {"q", {0.5, 0.3}}}},
                {"controller", {{"kind", "pd_gravity"}, {"kp", {40, 20}}, {"kd", {4, 2}}}},
                {"observers", {{{"kind", "momentum"}, {"use_tau_cmd", true}}}},
                {"metrics", {{"from", 0.5}}}};
  }
};

json Pulse(const char* joint, double start, double duration, double amplitude,
           const char* shape = "half_sine") {
  return {{"kind", "joint_torque"}, {"shape", shape},       {"joint", joint},
          {"start", start},         {"duration", duration}, {"amplitude", amplitude}};
}

struct Ran {
  PreparedRun run;
  Record record;
  json metrics;
  RunView View() const { return MakeRunView(run, 0, "", false, record, metrics); }
};
Ran RunArm(const json& doc, const std::string& file) {
  Ran r{PrepareRun(ParseScenario(doc, file, RegisteredStudyCatalog())), {}, {}};
  r.record = ExecuteRun(r.run).record;
  r.metrics = ComputeMetrics(r.run, r.record);
  r.metrics["collision"] = CollisionMetrics(r.View(), r.record);
  return r;
}

// An impact whose onset lies between two rows: its window starts at the first row whose true
// torque is non-zero (the row before is zero), so no detection comes earlier than one row past
// it (the scoring lag). With a threshold every non-zero estimate crosses, the old window (one
// row early, on a row of zero truth) gave a delay under that bound.
TEST(CollisionScoring, WindowAtFirstNonZeroTruth) {
  Arm a;
  json doc = a.Doc(2.0);
  const double onset = 1.0004;
  doc["disturbances"] = json::array({Pulse("j1", onset, 0.05, 3.0)});
  doc["detection"] = {{"threshold", {1e-300, 1e-300}}};
  Ran r = RunArm(doc, a.file);
  const RecordLayout& L = r.record.layout;
  const json& w = r.metrics["collision"]["windows"][0];
  const long first = w["first_row"];
  EXPECT_EQ(r.record.At(first - 1, L.tau_ext), 0);
  EXPECT_NE(r.record.At(first, L.tau_ext), 0);
  EXPECT_EQ(first, 1001);
  const double delay = r.metrics["collision"]["observers"]["momentum"]["delay_mean_s"];
  EXPECT_GE(delay, (first + 1) * 1e-3 - onset - 1e-12);
}

// Two overlapping pulses on joint 1: the error is taken once per row of their union (rows
// [first + 1, end + 1) of each, the scoring lag), not once per event.
TEST(CollisionScoring, ErrorOverTheUnionOfEventRows) {
  Arm a;
  json doc = a.Doc(2.0);
  doc["disturbances"] =
      json::array({Pulse("j1", 1.0, 0.2, 2.0, "pulse"), Pulse("j1", 1.1, 0.2, 1.0, "pulse")});
  doc["detection"] = {{"threshold", {0.5, 0.5}}};
  Ran r = RunArm(doc, a.file);
  const RecordLayout& L = r.record.layout;
  std::vector<char> in(r.record.rows, 0);
  for (const auto& w : r.metrics["collision"]["windows"])
    for (long k = w["first_row"].get<long>() + 1; k < w["end_row"].get<long>() + 1; ++k) in[k] = 1;
  double sq = 0;
  long rows = 0;
  for (long k = 0; k < r.record.rows; ++k)
    if (in[k]) {
      const double d = r.record.At(k, L.tau_ext_hat[0]) - r.record.At(k - 1, L.tau_ext);
      sq += d * d, ++rows;
    }
  // Every estimate row whose truth is non-zero (the two positive pulses never cancel), once.
  long nonzero = 0;
  for (long k = 1; k < r.record.rows; ++k) nonzero += r.record.At(k - 1, L.tau_ext) != 0;
  EXPECT_EQ(rows, nonzero);
  EXPECT_GE(rows, 300);  // 1.0 to 1.3 s (the second pulse's last row by round-off: 1.3 - 1.1 < 0.2)
  const double rms = r.metrics["collision"]["observers"]["momentum"]["ext_error_rms"][0];
  EXPECT_NEAR(rms, std::sqrt(sq / rows), 1e-12 * std::sqrt(sq / rows));
}

// Every row from metrics.from on is exactly one of: event, guard, event-free; an event ending
// where end + guard is not a float-exact sum (17.106 + 0.3) leaves no row in neither.
TEST(CollisionScoring, RowsPartitionedNoFloatTies) {
  Arm a;
  json doc = a.Doc(18.0);
  doc["disturbances"] = json::array({Pulse("j1", 17.056, 0.05, 3.0)});
  doc["detection"] = {{"threshold", {0.5, 0.5}}};
  Ran r = RunArm(doc, a.file);
  const json& c = r.metrics["collision"];
  EXPECT_EQ(
      c["event_rows"].get<long>() + c["guard_rows"].get<long>() + c["event_free_rows"].get<long>(),
      r.record.rows - 500);
  EXPECT_EQ(c["guard_rows"].get<long>(), 300);
}

// A small impact on joint 1 (under its threshold) followed within its guard by a large one on
// joint 2: the joint-2 alarm does not detect the joint-1 impact.
TEST(CollisionScoring, DetectionOnEventsJoint) {
  Arm a;
  json doc = a.Doc(2.0);
  doc["disturbances"] = json::array({Pulse("j1", 1.0, 0.05, 0.5), Pulse("j2", 1.15, 0.05, 5.0)});
  doc["detection"] = {{"threshold", {1.0, 1.0}}};
  Ran r = RunArm(doc, a.file);
  const json& m = r.metrics["collision"]["observers"]["momentum"];
  EXPECT_EQ(m["events_scored"], 2);
  EXPECT_EQ(m["detected"], 1) << m["per_event"].dump();
  EXPECT_TRUE(m["per_event"][0]["delay"].is_null());
  EXPECT_TRUE(m["per_event"][1]["delay"].is_number());
  // The contact link of a joint torque on joint 2 is link 2, found from the residual.
  EXPECT_EQ(m["per_event"][1]["link"], 2);
  EXPECT_EQ(m["per_event"][1]["link_estimated"], 2);
}

// The thresholds come from the collision-free calibration runs: scaling the scored run's
// estimate tenfold leaves them bit for bit unchanged (an in-sample quantile would scale too).
TEST(CollisionScoring, ThresholdsNeverFromTheScoredRun) {
  Arm a;
  json doc = a.Doc(2.0);
  doc["sensors"] = {{"position", {{"noise_std", 1e-5}}}};
  doc["disturbances"] = json::array({Pulse("j1", 1.2, 0.05, 3.0)});
  doc["detection"] = {{"quantile", 0.999}};
  Ran r = RunArm(doc, a.file);
  const json before = r.metrics["collision"]["observers"]["momentum"]["threshold"];
  Record perturbed = r.record;
  for (long k = 0; k < perturbed.rows; ++k)
    for (int j = 0; j < 2; ++j) perturbed.Row(k)[perturbed.layout.tau_ext_hat[0] + j] *= 10;
  const json after =
      CollisionMetrics(MakeRunView(r.run, 0, "", false, perturbed, r.metrics), perturbed);
  EXPECT_EQ(after["observers"]["momentum"]["threshold"], before);
  EXPECT_GT(before[0].get<double>(), 0);
  EXPECT_EQ(r.metrics["collision"]["calibration"]["runs"], 2);
  for (const auto& seed : r.metrics["collision"]["calibration"]["seeds"])
    EXPECT_NE(seed.get<std::uint64_t>(), r.run.scenario.seed);
}

// Over the threshold scales the false-alarm rate never rises and the delay (misses at their
// window's end) never falls: an operating curve a user can pick a threshold from.
TEST(CollisionScoring, OperatingCurveIsMonotone) {
  Arm a;
  json doc = a.Doc(4.0);
  doc["sensors"] = {{"position", {{"noise_std", 3e-5}}}};
  // json::array: a one-element braced list of a json is that json under clang, not an array.
  doc["disturbances"] = json::array({{{"kind", "impacts"},
                                      {"count", 6},
                                      {"duration", 0.05},
                                      {"amplitude", 3},
                                      {"amplitude_min", 0.3}}});
  doc["detection"] = {{"quantile", 0.99}};
  Ran r = RunArm(doc, a.file);
  const json& curve = r.metrics["collision"]["observers"]["momentum"]["operating_curve"];
  ASSERT_EQ(curve.size(), ThresholdScales().size());
  bool some_alarm = false;
  for (size_t c = 1; c < curve.size(); ++c) {
    EXPECT_LE(curve[c]["false_alarms_per_min"].get<double>(),
              curve[c - 1]["false_alarms_per_min"].get<double>());
    EXPECT_GE(curve[c]["delay_with_misses_s"].get<double>(),
              curve[c - 1]["delay_with_misses_s"].get<double>());
    EXPECT_LE(curve[c]["detection_rate"].get<double>(),
              curve[c - 1]["detection_rate"].get<double>());
    some_alarm |= curve[c - 1]["false_alarms_per_min"].get<double>() > 0;
  }
  EXPECT_TRUE(some_alarm) << "a curve with no false alarm at any scale tests nothing";
}

// A synthetic estimate: the true external torque (one row late) plus a known noise, scored
// against hand-made collision-free test blocks. The delay is the first row past the truth's
// first row whose estimate exceeds the threshold; the false alarms are the blocks whose known
// peak exceeds it, per minute of the blocks' time.
TEST(CollisionScoring, SyntheticDelayAndAlarms) {
  Arm a;
  json doc = a.Doc(2.0);
  doc["disturbances"] = json::array({Pulse("j2", 1.0, 0.1, 2.0, "ramp")});  // rises 20 N m/s, holds
  doc["detection"] = {{"threshold", {1.0, 1.0}}, {"guard", 0.1}};
  Ran r = RunArm(doc, a.file);
  Record rec = r.record;
  const RecordLayout& L = rec.layout;
  // est_j(k) = tau_ext_j(k - 1) + 0.05 (-1)^k, the ramp's truth 20 (t_i - 1) from row 1001 on.
  for (long k = 1; k < rec.rows; ++k)
    for (int j = 0; j < 2; ++j)
      rec.Row(k)[L.tau_ext_hat[0] + j] = rec.At(k - 1, L.tau_ext + j) + 0.05 * (k % 2 ? -1 : 1);
  // By hand: row 1048 (even) 0.94 + 0.05 < 1, row 1049 (odd) 0.96 - 0.05, row 1050 (even)
  // 0.98 + 0.05 = 1.03 > 1: the first alarm, a delay of 1.050 - 1.0 = 50 ms.
  const long expect = 1050;
  EXPECT_GT(rec.At(expect, L.tau_ext_hat[0] + 1), 1.0);
  EXPECT_LT(rec.At(expect - 2, L.tau_ext_hat[0] + 1), 1.0);
  CollisionFreeRuns free;
  free.threshold = {{1.0, 1.0}};
  free.block_rows = 100;
  // 30 blocks of 0.1 s (3 s of test time); noise peaks 0.5, and 1.2 in blocks 4, 9 and 17.
  free.block_score = {std::vector<double>(30, 0.5)};
  for (int b : {4, 9, 17}) free.block_score[0][b] = 1.2;
  free.alarm_onsets = {3};
  free.test_s = 3.0;
  free.test_seeds = {1, 2, 3};
  const json m = CollisionMetrics(r.View(), rec, free)["observers"]["momentum"];
  EXPECT_NEAR(m["delay_mean_s"].get<double>(), expect * 1e-3 - 1.0, 1e-12);
  EXPECT_EQ(m["false_alarms"], 3);
  EXPECT_NEAR(m["false_alarms_per_min"].get<double>(), 3 / (3.0 / 60), 1e-9);  // 60 per minute
  // Wilson 95 % of 3 / 30, times 30 blocks / 0.05 min.
  const double z = 1.959963984540054, n = 30, p = 0.1, z2n = z * z / n;
  const double mid = (p + z2n / 2) / (1 + z2n),
               half = z * std::sqrt(p * (1 - p) / n + z2n / (4 * n)) / (1 + z2n);
  EXPECT_NEAR(m["false_alarms_per_min_ci95"][0].get<double>(), (mid - half) * 600, 1e-9);
  EXPECT_NEAR(m["false_alarms_per_min_ci95"][1].get<double>(), (mid + half) * 600, 1e-9);
  // AUC: the event's score (its peak 2.05) beats every block.
  EXPECT_EQ(m["auc"], 1.0);
}

}  // namespace
}  // namespace armbench::test_collision_scoring
