// SPDX-License-Identifier: MIT
// Disturbances and the collision figures, on a 1-DOF pendulum whose model the observers know
// exactly (no noise, no friction): the shapes, a constant external torque estimated by every
// observer, the momentum observer's detection delay against the bound its gain gives, and an
// obstacle contact whose ground truth is MuJoCo's constraint force mapped to the joint.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <vector>

#include "cli_support.h"
#include "runner/batch.h"
#include "runner/metrics.h"
#include "runner/runner.h"
#include "scenario/scenario.h"
#include "scenario/time_profile.h"
#include "studies/collision/collision_metrics.h"
#include "studies/study.h"

namespace armbench::test_disturbances {
namespace {

using armbench::testing::ScratchDir;
using armbench::testing::WriteFile;
using nlohmann::json;

// Pendulum: hinge about y, mass 1 kg at (0, 0, -0.3), M = 0.09 + 0.002 + 0.01 = 0.102 kg m^2;
// a capsule along the link so an obstacle can touch it (contype 0 as models/er3.xml).
const char* kPendulumXml = R"(<mujoco model="pendulum">
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <default><geom contype="0" conaffinity="0"/></default>
  <worldbody>
    <body name="link">
      <joint name="j1" type="hinge" axis="0 1 0" armature="0.01"/>
      <inertial pos="0 0 -0.3" mass="1" diaginertia="0.002 0.002 0.002"/>
      <geom type="capsule" fromto="0 0 0 0 0 -0.3" size="0.02" mass="0"/>
      <site name="tip" pos="0 0 -0.3"/>
    </body>
  </worldbody>
  <actuator><motor joint="j1"/></actuator>
</mujoco>)";
constexpr double kM = 0.102;

struct Pendulum {
  ScratchDir dir;
  std::string file;
  Pendulum() {
    WriteFile(dir / "pendulum.xml", kPendulumXml);
    file = dir / "s.json";
  }
  // Holds q = 0.5 rad with PD + gravity (kp 20, kd 2: omega_n = 14 rad/s, zeta = 0.7).
  json Doc(double duration) const {
    return json{{"model", "pendulum.xml"},
                {"duration", duration},
                {"initial", {{"q", {0.5}}}},
                {"reference", {{"kind", "setpoint"}, {"q", {0.5}}}},
                {"controller", {{"kind", "pd_gravity"}, {"kp", 20}, {"kd", 2}}},
                {"observers",
                 {{{"kind", "linear"}},
                  {{"kind", "stsmo"}},
                  {{"kind", "momentum"}, {"use_tau_cmd", true}}}},
                {"metrics", {{"from", 0.5}}}};
  }
};

struct Ran {
  PreparedRun run;
  Record record;
  json metrics;
};
Ran RunScenario(const json& doc, const std::string& file, const BetweenSteps& between = nullptr) {
  Ran r{PrepareRun(ParseScenario(doc, file, RegisteredStudyCatalog())), {}, {}};
  r.record = ExecuteRun(r.run, between).record;
  r.metrics = ComputeMetrics(r.run, r.record);
  if (r.record.layout.tau_ext >= 0)  // what the collision study's post-run hook adds
    r.metrics["collision"] =
        CollisionMetrics(MakeRunView(r.run, 0, "", false, r.record, r.metrics), r.record);
  return r;
}

// Each pulse shape (step, ramp, pulse, half sine, sinusoid) has its value at sample times and its
// end time as defined: e.g. a ramp is halfway at half its duration, a half sine peaks mid-pulse.
TEST(TimeProfile, Shapes) {
  TimeProfile p{PulseShape::kStep, 1.0, 0.0, 2.0, 1.0};
  EXPECT_EQ(p.At(0.999), 0);
  EXPECT_EQ(p.At(1.0), 2);
  EXPECT_EQ(p.At(50), 2);
  EXPECT_EQ(p.End(10), 10);
  p.shape = PulseShape::kRamp, p.duration = 0.5;
  EXPECT_DOUBLE_EQ(p.At(1.25), 1.0);
  EXPECT_EQ(p.At(3), 2);
  p.shape = PulseShape::kPulse;
  EXPECT_EQ(p.At(1.49), 2);
  EXPECT_EQ(p.At(1.5), 0);
  EXPECT_EQ(p.End(10), 1.5);
  p.shape = PulseShape::kHalfSine;
  EXPECT_DOUBLE_EQ(p.At(1.25), 2.0);
  EXPECT_EQ(p.At(1.6), 0);
  p.shape = PulseShape::kSinusoid, p.duration = 0, p.frequency = 2;
  EXPECT_NEAR(p.At(1.125), 2.0, 1e-12);  // quarter period of 2 Hz
}

// A constant external torque A = 2 N m from t = 1 s on. After the PD loop has settled (1.5 s,
// > 7 time constants 1/(zeta omega_n) = 0.1 s) the plant is at rest and the total torque is
// constant, so the linear observer and the momentum residual (both linear, with zero
// steady-state error for a constant input) converge to A: the bound is 1 % of A, what is left
// of the settling motion. The STSMO's discrete sign term keeps tau_hat chattering by about
// M k3 Ts = 0.102 x 1800 x 1e-3 = 0.18 N m per sample (docs/observer-study.md); the limit cycle
// of the sign term can leave th3~ anywhere in a band of twice that around the true value, so its
// bound is 2 M k3 Ts plus 1 %, and its time average (the chatter is symmetric) within 1 % + 1/10
// of M k3 Ts.
TEST(Disturbances, ConstantTorqueEveryObserver) {
  Pendulum p;
  json doc = p.Doc(4.0);
  const double A = 2.0;
  doc["disturbances"] = {
      {{"kind", "joint_torque"}, {"joint", "j1"}, {"start", 1.0}, {"amplitude", A}}};
  Ran r = RunScenario(doc, p.file);
  const RecordLayout& L = r.record.layout;
  ASSERT_GE(L.tau_ext, 0);
  const double chatter = kM * 1800 * 1e-3;
  const double bound[3] = {0.01 * A, 2 * chatter + 0.01 * A, 0.01 * A};
  const double mean_bound[3] = {0.01 * A, 0.1 * chatter + 0.01 * A, 0.01 * A};
  for (int i = 0; i < 3; ++i) {
    double worst = 0, sum = 0;
    for (long k = 2500; k < r.record.rows; ++k) {
      EXPECT_EQ(r.record.At(k - 1, L.tau_ext), A);
      const double e = r.record.At(k, L.tau_ext_hat[i]) - A;
      worst = std::fmax(worst, std::fabs(e));
      sum += e;
    }
    EXPECT_LT(worst, bound[i]) << L.observer_ids[i];
    EXPECT_LT(std::fabs(sum / (r.record.rows - 2500)), mean_bound[i]) << L.observer_ids[i];
    std::printf("%s: max |error| %.4g (bound %.4g), mean error %.3g\n", L.observer_ids[i].c_str(),
                worst, bound[i], sum / (r.record.rows - 2500));
    EXPECT_GT(worst, 0) << L.observer_ids[i] << ": an estimate that is exact is suspicious";
  }
  // And before the onset, the ground truth is zero.
  for (long k = 0; k < 1000; ++k) EXPECT_EQ(r.record.At(k, L.tau_ext), 0);
}

// Step of A = 2 N m at t = 1 s, fixed threshold A / 2. The residual obeys r' = K_O (tau_ext - r)
// (observers/momentum.cc), so without the velocity filter it crosses A / 2 after ln 2 / K_O
// (6.9 ms at K_O = 100). The 50 Hz low-pass on the finite-difference velocity adds at most its
// time constant 1 / (2 pi 50) = 3.2 ms, the one-step scoring lag and the discrete crossing one
// step each: delay in [ln 2 / K_O - 1 ms, ln 2 / K_O + 3.2 ms + 2 ms]. No alarm before the onset.
TEST(Disturbances, MomentumDelayWithinGainBound) {
  Pendulum p;
  for (double K_O : {50.0, 100.0, 200.0}) {
    json doc = p.Doc(2.0);
    const double A = 2.0;
    doc["observers"] = {{{"kind", "momentum"}, {"use_tau_cmd", true}, {"K_O", K_O}}};
    doc["disturbances"] = {
        {{"kind", "joint_torque"}, {"joint", "j1"}, {"start", 1.0}, {"amplitude", A}}};
    doc["detection"] = {{"threshold", A / 2}};
    Ran r = RunScenario(doc, p.file);
    const json& m = r.metrics["collision"]["observers"]["momentum"];
    ASSERT_EQ(m["detected"], 1) << m.dump();
    const double delay = m["delay_mean_s"];
    const double ideal = std::log(2.0) / K_O;
    EXPECT_GE(delay, ideal - 1e-3) << K_O;
    EXPECT_LE(delay, ideal + 1 / (2 * M_PI * 50) + 2e-3) << K_O;
    EXPECT_EQ(m["false_alarms"], 0);
    const RecordLayout& L = r.record.layout;
    for (long k = 500; k <= 1000; ++k)
      EXPECT_LT(std::fabs(r.record.At(k, L.tau_ext_hat[0])), A / 2)
          << "alarm before onset, row " << k;
  }
}

// The pendulum, sent from 0 to 1 rad, swings into a sphere on its arc at 0.6 rad: the ground
// truth is zero in every step without contact and, with contact, equal to qfrc_constraint (the
// pendulum has no joint limit, so every constraint row is a contact row).
TEST(Disturbances, ContactIsConstraintForce) {
  Pendulum p;
  json doc = p.Doc(1.5);
  doc["initial"]["q"] = {0.0};
  doc["reference"]["q"] = {1.0};
  const double a = 0.6, l = 0.2;  // contact point on the capsule's axis, 0.2 m from the hinge
  doc["disturbances"] = {{{"kind", "obstacle"},
                          {"geom", "sphere"},
                          {"pos", {-(l * std::sin(a)) - 0.0, 0.0, -(l * std::cos(a))}},
                          {"size", {0.03}}}};
  std::vector<double> constraint;
  Ran r = RunScenario(
      doc, p.file, [&](const mjModel*, mjData* d) { constraint.push_back(d->qfrc_constraint[0]); });
  const RecordLayout& L = r.record.layout;
  ASSERT_EQ(static_cast<long>(constraint.size()), r.record.rows);
  long in_contact = 0, free = 0;
  for (long k = 0; k < r.record.rows; ++k) {
    const double tau = r.record.At(k, L.tau_ext);
    if (r.record.At(k, L.contact) > 0.5) {
      ++in_contact;
      EXPECT_NEAR(tau, constraint[k], 1e-9 * (1 + std::fabs(constraint[k]))) << k;
    } else {
      ++free;
      EXPECT_EQ(tau, 0) << k;
      EXPECT_EQ(constraint[k], 0) << k;
    }
  }
  EXPECT_GT(in_contact, 100);
  EXPECT_GT(free, 50);
  // The obstacle holds the pendulum back: the contact torque opposes the motion (q grows).
  EXPECT_LT(r.record.At(r.record.rows - 1, L.tau_ext), -0.1);
  EXPECT_GE(r.metrics["collision"]["events"].get<int>(), 1);
}

// J^T of a wrench: a force F x at the tip site (0.3 m below the hinge at q = 0) gives the hinge
// torque -0.3 F cos(q) ... checked against the ground-truth column at rest at q = 0.
TEST(Disturbances, WrenchMappedByJacobian) {
  Pendulum p;
  json doc = p.Doc(0.3);
  doc["metrics"]["from"] = 0.0;
  doc["initial"]["q"] = {0.0};
  doc["reference"]["q"] = {0.0};
  doc["disturbances"] = {{{"kind", "wrench"},
                          {"site", "tip"},
                          {"start", 0.1},
                          {"force", {1.0, 0, 0}},
                          {"amplitude", 2.0}}};
  Ran r = RunScenario(doc, p.file);
  const RecordLayout& L = r.record.layout;
  // Rotation about +y: the tip (0, 0, -l) moves along (-l cos q, 0, l sin q) per radian, so
  // tau = J^T F = -l cos(q) Fx; q stays within ~1e-2 rad of 0 over this short run.
  const long k = 150;
  const double q = r.record.At(k, L.q);
  EXPECT_NEAR(r.record.At(k, L.tau_ext), -0.3 * std::cos(q) * 2.0, 1e-9);
  EXPECT_EQ(r.record.At(50, L.tau_ext), 0);
}

// Random impacts: the same seed gives the same events, another seed other events, and every
// impact lies in its slot.
TEST(Disturbances, SeededImpactsAreReproducible) {
  Pendulum p;
  json doc = p.Doc(3.0);
  doc["disturbances"] = {{{"kind", "impacts"},
                          {"count", 5},
                          {"duration", 0.05},
                          {"amplitude", 1.0},
                          {"amplitude_min", 0.5}}};
  auto windows = [&](int seed) {
    json d = doc;
    d["seed"] = seed;
    PreparedRun run = PrepareRun(ParseScenario(d, p.file, RegisteredStudyCatalog()));
    return run.disturbances.windows();
  };
  const auto a = windows(1), b = windows(1), c = windows(2);
  ASSERT_EQ(a.size(), 5u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].onset, b[i].onset);
    const double slot = (3.0 - 0.5) / 5;
    EXPECT_GE(a[i].onset, 0.5 + i * slot);
    EXPECT_LE(a[i].end, 0.5 + (i + 1) * slot + 1e-12);
  }
  EXPECT_NE(a[0].onset, c[0].onset);
}

}  // namespace
}  // namespace armbench::test_disturbances
