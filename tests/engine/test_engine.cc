// SPDX-License-Identifier: MIT
// The runner: one update per control tick counted in steps, sample-and-hold, invariance to
// extra mj_forward calls, determinism, divergence detection, the sensor and friction models.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include "build_info.h"

#include <unistd.h>
#include <cmath>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include <Eigen/Cholesky>

#include "core/error.h"
#include "model/model_cache.h"
#include "runner/batch.h"
#include "runner/encoder_model.h"
#include "runner/runner.h"
#include "scenario/scenario.h"
#include "scenario/study_catalog.h"

namespace armbench::test_engine {
namespace {

using nlohmann::json;

const std::string kScenarioFile = std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/inline_test.json";

// This executable links the engine library alone (tests/CMakeLists.txt): its scenarios load
// against a catalog of no study, so loading and running one needs nothing of src/studies/.
std::shared_ptr<const StudyCatalog> NoStudies() {
  static const auto catalog =
      std::make_shared<const StudyCatalog>(StudyCatalog{{{"none", nullptr, ""}}, {}, nullptr});
  return catalog;
}

json Arm3Setpoint() {
  return json::parse(R"({
    "model": "../models/arm3.xml", "duration": 0.2,
    "initial": {"q": [0, 0, 0]},
    "reference": {"kind": "setpoint", "q": [1, 1, 1]},
    "controller": {"kind": "sofpd_s"},
    "sensors": {"position": {"noise_std": 1e-4, "resolution": 1e-5}},
    "seed": 7
  })");
}

// Forwards to the real controller and records when it was called.
class CountingController final : public Controller {
 public:
  explicit CountingController(std::unique_ptr<Controller> inner) : inner_(std::move(inner)) {}
  void Reset(const Eigen::VectorXd& q0) override { inner_->Reset(q0); }
  UpdateStatus Update(const ControlInput& in, Eigen::Ref<Eigen::VectorXd> tau) override {
    times.push_back(in.t);
    return inner_->Update(in, tau);
  }
  std::vector<std::string> SignalNames() const override { return inner_->SignalNames(); }
  const Eigen::VectorXd& Signal(int k) const override { return inner_->Signal(k); }
  std::vector<double> times;

 private:
  std::unique_ptr<Controller> inner_;
};

// With control_period_steps = 5, a 200-step run updates the controller 40 times at t = 5 ms * k
// (extra mj_forward calls add no tick), and the commanded torque is held between ticks.
TEST(Runner, OncePerControlTick) {
  json doc = Arm3Setpoint();
  doc["control_period_steps"] = 5;
  PreparedRun run = PrepareRun(ParseScenario(doc, kScenarioFile, NoStudies()));
  auto* counter = new CountingController(std::move(run.controller));
  run.controller.reset(counter);
  // Extra mj_forward calls between steps must not add ticks (they do call mjcb_control).
  RunOutput out = ExecuteRun(run, [](const mjModel* m, mjData* d) {
    mj_forward(m, d);
    mj_forward(m, d);
  });
  ASSERT_EQ(run.steps, 200);
  ASSERT_EQ(counter->times.size(), 40u);
  for (size_t i = 0; i < counter->times.size(); ++i)
    EXPECT_NEAR(counter->times[i], i * 5e-3, 1e-12);
  // Sample-and-hold: the commanded torque changes only at tick steps.
  const auto& L = out.record.layout;
  for (long k = 1; k < out.record.rows; ++k) {
    if (k % 5 == 0) continue;
    for (int j = 0; j < 3; ++j)
      EXPECT_EQ(out.record.At(k, L.tau_cmd + j), out.record.At(k - 1, L.tau_cmd + j));
  }
}

// A plugin that cannot go on stops the run at the step where it says so, named in the message.
class FailingController final : public Controller {
 public:
  explicit FailingController(std::unique_ptr<Controller> inner, int fail_at_tick)
      : inner_(std::move(inner)), fail_at_tick_(fail_at_tick) {}
  void Reset(const Eigen::VectorXd& q0) override { inner_->Reset(q0); }
  UpdateStatus Update(const ControlInput& in, Eigen::Ref<Eigen::VectorXd> tau) override {
    const UpdateStatus inner = inner_->Update(in, tau);
    return ticks_++ == fail_at_tick_ ? UpdateStatus::Failed("filter state left its range") : inner;
  }
  std::vector<std::string> SignalNames() const override { return inner_->SignalNames(); }
  const Eigen::VectorXd& Signal(int k) const override { return inner_->Signal(k); }

 private:
  std::unique_ptr<Controller> inner_;
  int fail_at_tick_, ticks_ = 0;
};

// A controller that fails at its 7th tick stops the run with RunFailed naming the scenario file,
// t = 0.007 s, the plugin (sofpd_s) and its message.
TEST(Runner, PluginFailureStopsRun) {
  PreparedRun run = PrepareRun(ParseScenario(Arm3Setpoint(), kScenarioFile, NoStudies()));
  run.controller = std::make_unique<FailingController>(std::move(run.controller), 7);
  try {
    ExecuteRun(run);
    FAIL() << "expected RunFailed";
  } catch (const RunFailed& e) {
    EXPECT_EQ(std::string(e.what()), std::string(kScenarioFile) +
                                         ": run failed at t = 0.007 s: controller sofpd_s: filter "
                                         "state left its range");
  }
}

// Model and data apart: the plant and the nominal models of every run of one scenario are
// compiled once and shared; each run steps its own mjData, with the same numbers.
TEST(Runner, ShareOneCompiledModel) {
  const Scenario s = ParseScenario(Arm3Setpoint(), kScenarioFile, NoStudies());
  PreparedRun a = PrepareRun(s), b = PrepareRun(s);
  EXPECT_EQ(a.model.get(), b.model.get());
  EXPECT_EQ(s.models->Compilations(s.model), 1);  // arm3.xml: the plant and the controller's model
  EXPECT_EQ(ExecuteRun(a).record.data, ExecuteRun(b).record.data);
}

// Each child used to open er3.xml again (127 opens for the 18-run noise study); every child of the
// scenario, every run prepared from it and any other scenario the process loads share the one
// compilation of each file (ProcessModelCache).
TEST(Runner, NoiseStudyCompilesEachModelOnce) {
  const Scenario s =
      LoadScenario(std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/er3_noise_study.json",
                   {"report=none"}, NoStudies());
  const std::vector<ChildSpec> children = ExpandChildren(s);
  ASSERT_EQ(children.size(), 18u);
  std::vector<PreparedRun> runs;
  for (const ChildSpec& c : children) runs.push_back(PrepareRun(ChildScenario(s, c)));
  EXPECT_EQ(s.models->Compilations(s.model), 1);  // er3.xml: plant and every nominal model
  EXPECT_EQ(runs.front().model.get(), runs.back().model.get());
  const Scenario other =
      LoadScenario(std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/er3_table2.json", {"report=none"},
                   NoStudies());
  EXPECT_EQ(other.models.get(), s.models.get());  // one cache per process
  EXPECT_EQ(PrepareRun(other).model.get(), runs.front().model.get());
  EXPECT_EQ(s.models->Compilations(s.model), 1);
}

// The per-process cache never serves a model file that changed on disk since it was compiled.
TEST(Runner, CacheRecompilesChangedFile) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("armbench_cache_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "arm.xml").string();
  fs::copy_file(std::string(ARMBENCH_SOURCE_DIR) + "/models/arm3.xml", path,
                fs::copy_options::overwrite_existing);
  ModelCache cache;
  const auto first = cache.Get(path, "test");
  EXPECT_EQ(cache.Get(path, "test").get(), first.get());
  std::ofstream(path, std::ios::app) << "<!-- changed -->\n";
  fs::last_write_time(path, fs::last_write_time(path) + std::chrono::seconds(2));
  EXPECT_NE(cache.Get(path, "test").get(), first.get());
  EXPECT_EQ(cache.Compilations(path), 2);
  fs::remove_all(dir);
}

// An extra mj_forward after every step (it calls mjcb_control too) leaves the whole record
// bitwise the same as a run without it.
TEST(Runner, ExtraForwardSameResults) {
  PreparedRun a = PrepareRun(ParseScenario(Arm3Setpoint(), kScenarioFile, NoStudies()));
  PreparedRun b = PrepareRun(ParseScenario(Arm3Setpoint(), kScenarioFile, NoStudies()));
  RunOutput ra = ExecuteRun(a);
  RunOutput rb = ExecuteRun(b, [](const mjModel* m, mjData* d) { mj_forward(m, d); });
  ASSERT_EQ(ra.record.data.size(), rb.record.data.size());
  EXPECT_EQ(0, std::memcmp(ra.record.data.data(), rb.record.data.data(),
                           ra.record.data.size() * sizeof(double)));
}

// The same scenario and seed give identical records on the main thread and on two other
// threads; another seed gives a different record.
TEST(Runner, SameSeedSameNumbersOnAnyThread) {
  auto run_once = [] {
    PreparedRun r = PrepareRun(ParseScenario(Arm3Setpoint(), kScenarioFile, NoStudies()));
    return ExecuteRun(r).record.data;
  };
  std::vector<double> main_thread = run_once();
  std::vector<double> t1, t2;
  std::thread a([&] { t1 = run_once(); });
  std::thread b([&] { t2 = run_once(); });
  a.join();
  b.join();
  EXPECT_EQ(main_thread, t1);
  EXPECT_EQ(main_thread, t2);
  json other = Arm3Setpoint();
  other["seed"] = 8;
  PreparedRun r = PrepareRun(ParseScenario(other, kScenarioFile, NoStudies()));
  EXPECT_NE(ExecuteRun(r).record.data, main_thread);  // the seed does matter
}

// The measured angle the controller gets is quantised to the 1e-5 rad step and differs from the
// true angle by noise of the configured size (largest difference between 1e-5 and 1e-3 rad).
TEST(Runner, SeesMeasuredNotTrueAngles) {
  PreparedRun run = PrepareRun(ParseScenario(Arm3Setpoint(), kScenarioFile, NoStudies()));
  RunOutput out = ExecuteRun(run);
  const auto& L = out.record.layout;
  double max_diff = 0;
  for (long k = 0; k < out.record.rows; ++k) {
    const double qm = out.record.At(k, L.q_meas);
    EXPECT_NEAR(std::remainder(qm, 1e-5), 0.0, 1e-12);  // quantised to the resolution
    max_diff = std::max(max_diff, std::fabs(qm - out.record.At(k, L.q)));
  }
  EXPECT_GT(max_diff, 1e-5);  // noise is there
  EXPECT_LT(max_diff, 1e-3);  // and of the configured size (std 1e-4)
}

// With torque_limit "clamp" the applied torque stays within 50/30/30 N m though the command
// exceeds it; with "ignore" the plant applies the torque beyond the limit.
TEST(Runner, TorqueLimitClampOrIgnore) {
  json doc = Arm3Setpoint();
  doc["controller"] = json::parse(R"({"kind": "lopd_s"})");  // unsaturated: exceeds 50/30/30
  doc["duration"] = 1.0;
  doc["reference"]["q"] = json::parse("[3.14159, 3.14159, 3.14159]");
  doc["plant"]["torque_limit"] = "clamp";
  PreparedRun c = PrepareRun(ParseScenario(doc, kScenarioFile, NoStudies()));
  RunOutput rc = ExecuteRun(c);
  doc["plant"]["torque_limit"] = "ignore";
  PreparedRun i = PrepareRun(ParseScenario(doc, kScenarioFile, NoStudies()));
  RunOutput ri = ExecuteRun(i);
  const auto& L = rc.record.layout;
  const double limits[3] = {50, 30, 30};
  double peak_cmd = 0, peak_ignored = 0;
  for (long k = 0; k < rc.record.rows; ++k) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_LE(std::fabs(rc.record.At(k, L.tau + j)), limits[j] + 1e-12);
      peak_cmd = std::max(peak_cmd, std::fabs(rc.record.At(k, L.tau_cmd + j)) / limits[j]);
      peak_ignored = std::max(peak_ignored, std::fabs(ri.record.At(k, L.tau + j)) / limits[j]);
    }
  }
  EXPECT_GT(peak_cmd, 1.0);      // the command exceeded the limit ...
  EXPECT_GT(peak_ignored, 1.0);  // ... and with "ignore" the plant applied it
}

// A diverging simulation (kp 1e9, torque limit ignored) ends in RunFailed "run failed at t = ..."
// instead of being reset and run on.
TEST(Runner, DivergenceIsReportedNotReset) {
  json doc = Arm3Setpoint();
  doc["controller"] = json::parse(R"({"kind": "pd_gravity", "kp": 1e9, "kd": 1e7})");
  doc["plant"]["torque_limit"] = "ignore";
  PreparedRun run = PrepareRun(ParseScenario(doc, kScenarioFile, NoStudies()));
  try {
    ExecuteRun(run);
    FAIL() << "expected RunFailed";
  } catch (const RunFailed& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("run failed at t = "));
  }
}

// The plant's joint friction is eq. (2): the first step's acceleration matches MuJoCo's Euler
// update with f = 5.5 N m on joint 1, within 1e-9 relative.
TEST(Runner, PlantFrictionIsEquationTwo) {
  // Joint 1 moving at 1 rad/s with Coulomb 5 and offset 0.5 N m: eq. (2) gives f = 5.5 N m.
  // The first Euler step must then satisfy MuJoCo's Euler update, which treats the MJCF joint
  // damping D implicitly: (M + h D)(qd1 - qd0)/h = tau - bias - D qd0 - f(qd0).
  json doc = Arm3Setpoint();
  doc["duration"] = 0.002;
  doc["controller"] =
      json::parse(R"({"kind": "pd_gravity", "kp": 1e-9, "kd": 0, "feedforward": false})");
  doc["sensors"]["position"] = json::parse(R"({"noise_std": 0, "resolution": 0})");
  doc["plant"]["friction"] =
      json::parse(R"({"coulomb": [5, 0, 0], "viscous": [0, 0, 0], "offset": [0.5, 0, 0]})");
  doc["initial"]["q"] = json::parse("[0, 0.3, -0.2]");
  doc["initial"]["qd"] = json::parse("[1.0, 0, 0]");
  PreparedRun run = PrepareRun(ParseScenario(doc, kScenarioFile, NoStudies()));
  RunOutput out = ExecuteRun(run);
  const auto& L = out.record.layout;
  NominalDynamics dyn(LoadMjcf(run.scenario.model, "test"), FrictionParams::Zero(3));
  Eigen::VectorXd q(3), qd(3), tau(3), bias(3), accel(3);
  Eigen::MatrixXd M(3, 3);
  for (int j = 0; j < 3; ++j) {
    q[j] = out.record.At(0, L.q + j);
    qd[j] = out.record.At(0, L.qd + j);
    tau[j] = out.record.At(0, L.tau + j);
    accel[j] = (out.record.At(1, L.qd + j) - qd[j]) / 1e-3;
  }
  dyn.MassMatrix(q, M);
  dyn.Bias(q, qd, bias);
  Eigen::VectorXd D(3), f(3);
  for (int j = 0; j < 3; ++j) D[j] = run.model->dof_damping[j];
  f << 5.5, 0, 0;
  Eigen::MatrixXd lhs = M;
  lhs.diagonal() += 1e-3 * D;
  const Eigen::VectorXd expected = lhs.ldlt().solve(tau - bias - D.cwiseProduct(qd) - f);
  for (int j = 0; j < 3; ++j)
    EXPECT_NEAR(accel[j], expected[j], 1e-9 * (1 + std::fabs(expected[j])));
  EXPECT_LT(accel[0], -1.0);  // friction decelerates joint 1 noticeably
}

// Measure rounds to the 0.01 step (half away from zero); one seed gives one sequence of
// standard-normal draws, with mean 0 and variance 1 within 0.01 over 200 000 draws.
TEST(EncoderModel, QuantisesAndAddsNoise) {
  EncoderModel quant(0.0, 0.01, 3, 1);
  Eigen::VectorXd out(3);
  const double q[3] = {0.014, -0.016, 0.005};
  quant.Measure(q, out);
  EXPECT_DOUBLE_EQ(out[0], 0.01);
  EXPECT_DOUBLE_EQ(out[1], -0.02);
  EXPECT_DOUBLE_EQ(out[2], 0.01);  // round half away from zero
  EncoderModel a(1.0, 0.0, 1, 42), b(1.0, 0.0, 1, 42);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = a.StandardNormal();
    EXPECT_EQ(x, b.StandardNormal());
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
}

// Per joint: each joint its own level and step; a joint's deviates do not depend on the other
// joints' levels (it draws while any joint is noisy), and one level for every joint is the
// scalar sensor draw for draw.
TEST(EncoderModel, PerJointLevelsAndSteps) {
  const double q[3] = {0.1, 0.2, 0.3};
  Eigen::VectorXd noise(3), step = Eigen::VectorXd::Zero(3);
  noise << 1e-3, 0.0, 4e-3;
  EncoderModel per_joint(noise, step, 7), same(1e-3, 0.0, 3, 7);
  Eigen::VectorXd a(3), b(3);
  for (int k = 0; k < 50; ++k) {
    per_joint.Measure(q, a);
    same.Measure(q, b);
    EXPECT_EQ(a[0], b[0]);  // joint 1: the same level, the same draws
    EXPECT_EQ(a[1], q[1]);  // a noise-free joint
    EXPECT_NEAR(a[2] - q[2], 4.0 * (b[2] - q[2]), 1e-15);  // joint 3: the same deviate x 4
  }
  step << 0.0, 0.05, 0.0;
  EncoderModel quantised(Eigen::VectorXd::Zero(3), step, 7);
  quantised.Measure(q, a);
  EXPECT_EQ(a[0], q[0]);
  EXPECT_DOUBLE_EQ(a[1], 0.2);
  EXPECT_EQ(a[2], q[2]);
}

}  // namespace
}  // namespace armbench::test_engine
