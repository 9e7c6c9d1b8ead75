// SPDX-License-Identifier: MIT
// The cost of the plugins' model evaluations, counted: every registered plugin evaluates its
// nominal model at one state at most once per tick (one kinematics pass, one M, at most one
// factorisation), plugins of one run with the same rigid body share the work, and neither the
// caching nor the dynamics-only scratch model changes a single bit of M or the bias.
#include <gtest/gtest.h>
#include "build_info.h"

#include <cstring>

#include "controllers/registry.h"
#include "model/nominal_dynamics.h"
#include "observers/registry.h"
#include "registry_cases.h"
#include "runner/runner.h"
#include "scenario/scenario.h"
#include "studies/study.h"

namespace armbench::test_nominal_dynamics {
namespace {

const std::string kRoot = ARMBENCH_SOURCE_DIR;
const std::string kEr3 = kRoot + "/models/er3.xml";
const std::string kArm3 = kRoot + "/models/arm3.xml";

bool BitwiseEqual(const double* a, const double* b, int n) {
  return std::memcmp(a, b, sizeof(double) * n) == 0;
}

Eigen::VectorXd StateAt(int n, int k, double phase) {
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = std::sin(0.37 * k + i + phase) * 1.5;
  return q;
}

// M and the bias straight from MuJoCo on the full (unstripped) model, one fresh pass each.
struct PlainMujoco {
  explicit PlainMujoco(const std::string& path = kEr3) : m(LoadMjcf(path, "test")) {}
  MjModelPtr m;
  MjDataPtr d{mj_makeData(m.get())};
  void Eval(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::MatrixXd& M,
            Eigen::VectorXd& bias) {
    for (int i = 0; i < m->nv; ++i) d->qpos[i] = q[i], d->qvel[i] = qd[i];
    mj_kinematics(m.get(), d.get());
    mj_comPos(m.get(), d.get());
    mj_crb(m.get(), d.get());
    mj_comVel(m.get(), d.get());
    mj_rne(m.get(), d.get(), 0, d->qfrc_bias);
    mj_fullM(m.get(), M.data(), d->qM);
    for (int i = 0; i < m->nv; ++i) bias[i] = d->qfrc_bias[i];
  }
};

// M(q) and the bias from a shared evaluator (two users interleaved, other velocities between)
// and from a private one are bitwise MuJoCo's own, and each state places the arm once.
TEST(NominalDynamics, CachedSharedIsBitwiseMujoco) {
  PlainMujoco plain;
  const int n = plain.m->nv;
  // Two plugins sharing one evaluator, called interleaved, and one with its own.
  auto shared = std::make_shared<RigidBodyEvaluator>(LoadMjcf(kEr3, "test"));
  NominalDynamics a(shared, FrictionParams::Zero(n)), b(shared, FrictionParams::Zero(n));
  NominalDynamics own(LoadMjcf(kEr3, "test"), FrictionParams::Zero(n));
  Eigen::MatrixXd M_ref(n, n), M(n, n);
  Eigen::VectorXd bias_ref(n), bias(n);
  for (int k = 0; k < 40; ++k) {
    const Eigen::VectorXd q = StateAt(n, k, 0.0), qd = StateAt(n, k, 1.0);
    plain.Eval(q, qd, M_ref, bias_ref);
    for (NominalDynamics* dyn : {&a, &b, &own, &a}) {
      dyn->MassMatrix(q, M);
      dyn->Bias(q, qd, bias);
      ASSERT_TRUE(BitwiseEqual(M.data(), M_ref.data(), n * n)) << k;
      ASSERT_TRUE(BitwiseEqual(bias.data(), bias_ref.data(), n)) << k;
    }
    b.Bias(q, Eigen::VectorXd::Zero(n), bias);  // another velocity in between
    a.Bias(q, qd, bias);
    ASSERT_TRUE(BitwiseEqual(bias.data(), bias_ref.data(), n)) << k;
  }
  // 40 states: the shared evaluator placed the arm 40 times, the private one too.
  EXPECT_EQ(shared->counts().positions, 40);
  EXPECT_EQ(own.counts().positions, 40);
  EXPECT_EQ(a.counts().positions + b.counts().positions, 40);
  EXPECT_EQ(shared->counts().inertias, 40);
  EXPECT_EQ(shared->counts().factorisations, 0);  // nobody solved with M
}

// G(q) skips mj_comVel (the velocities at rest are zeros, written directly): still bitwise
// MuJoCo's full bias at zero velocity, on both arms, for +0 and -0 velocities alike.
TEST(NominalDynamics, GravityIsBitwiseBiasAtRest) {
  for (const std::string& path : {kEr3, kArm3}) {
    PlainMujoco plain(path);
    const int n = plain.m->nv;
    NominalDynamics dyn(LoadMjcf(path, "test"), FrictionParams::Zero(n));
    Eigen::MatrixXd M(n, n);
    Eigen::VectorXd bias_ref(n), g(n), qd(n);
    for (int k = 0; k < 200; ++k) {
      const Eigen::VectorXd q = StateAt(n, k, 0.5) * (k % 3 == 0 ? 0.0 : 2.0);
      plain.Eval(q, Eigen::VectorXd::Zero(n), M, bias_ref);
      dyn.Gravity(q, g);
      ASSERT_TRUE(BitwiseEqual(g.data(), bias_ref.data(), n)) << path << " " << k;
      qd.setConstant(-0.0);
      dyn.Bias(q, StateAt(n, k, 1.0), g);  // a moving state in between
      dyn.Bias(q, qd, g);
      ASSERT_TRUE(BitwiseEqual(g.data(), bias_ref.data(), n)) << path << " -0 " << k;
    }
  }
}

// FreeAcceleration, MassMatrix and Bias at one state compute each stage once; Gravity at that
// position adds one velocity pass only.
TEST(NominalDynamics, OneStateComputedOnce) {
  NominalDynamics dyn(LoadMjcf(kEr3, "test"), FrictionParams::Zero(6));
  const Eigen::VectorXd q = StateAt(6, 3, 0.0), qd = StateAt(6, 3, 1.0);
  Eigen::MatrixXd M(6, 6);
  Eigen::VectorXd out(6);
  dyn.FreeAcceleration(q, qd, out, &M);
  dyn.MassMatrix(q, M);
  dyn.Bias(q, qd, out);
  dyn.FreeAcceleration(q, qd, out, &M);
  const EvaluationCounts& c = dyn.counts();
  EXPECT_EQ(c.positions, 1);
  EXPECT_EQ(c.inertias, 1);
  EXPECT_EQ(c.factorisations, 1);
  EXPECT_EQ(c.velocities, 1);
  EXPECT_EQ(c.biases, 1);
  dyn.Gravity(q, out);  // same position, zero velocity: one more velocity pass only
  EXPECT_EQ(c.positions, 1);
  EXPECT_EQ(c.velocities, 2);
}

// Per-tick counts of one plugin along a moving measurement (Reset's own work excluded).
void ExpectAtMostOneEvaluationPerTick(const EvaluationCounts& before, const EvaluationCounts& after,
                                      long ticks, const std::string& name) {
  EXPECT_LE(after.positions - before.positions, ticks) << name;
  EXPECT_LE(after.inertias - before.inertias, ticks) << name;
  EXPECT_LE(after.factorisations - before.factorisations, ticks) << name;
  EXPECT_LE(after.velocities - before.velocities, ticks) << name;
  EXPECT_LE(after.biases - before.biases, ticks) << name;
  EXPECT_GE(after.positions - before.positions, ticks) << name << " evaluates its model";
}

// Every registered observer, in each of its modes, evaluates each stage of its nominal model
// at most once per tick over 50 ticks, and does evaluate it.
TEST(NominalDynamics, ObserverEvaluatesOncePerTick) {
  for (const auto& info : ObserverRegistry()) {
    for (const nlohmann::json& params : armbench::testing::ModeVariants(info.params())) {
      PluginSetup setup;
      setup.n = 6;
      setup.dt = 1e-3;
      MjModelPtr m = LoadMjcf(kEr3, "test");
      setup.layout = ResolveArm(m.get(), "test");
      setup.nominal = std::make_unique<NominalDynamics>(std::move(m), FrictionParams::Zero(6));
      const NominalDynamics* nominal = setup.nominal.get();
      auto obs = info.make(std::move(setup), ParseParams(info.params(), params, 6, "t", "o"));
      Eigen::VectorXd q = StateAt(6, 0, 0.0), tau = StateAt(6, 0, 2.0);
      obs->Reset(q);
      const EvaluationCounts before = nominal->counts();
      ObserverInput in;
      in.q_meas = &q;
      in.tau_applied = &tau;
      const long ticks = 50;
      for (long k = 1; k <= ticks; ++k) {
        in.t = k * 1e-3;
        q = StateAt(6, static_cast<int>(k), 0.0) * 0.01 + StateAt(6, 0, 0.0);
        obs->Update(in);
      }
      ExpectAtMostOneEvaluationPerTick(before, nominal->counts(), ticks,
                                       armbench::testing::CaseName(info.name, params));
    }
  }
}

// Every registered controller evaluates each stage of its nominal model at most once per tick
// over 50 ticks of a moving reference, and does evaluate it.
TEST(NominalDynamics, ControllerEvaluatesOncePerTick) {
  for (const auto& info : ControllerRegistry()) {
    PluginSetup setup;
    setup.n = 3;
    setup.dt = 1e-3;
    MjModelPtr m = LoadMjcf(kArm3, "test");
    setup.layout = ResolveArm(m.get(), "test");
    setup.nominal = std::make_unique<NominalDynamics>(std::move(m), FrictionParams::Zero(3));
    const NominalDynamics* nominal = setup.nominal.get();
    auto ctl = info.make(std::move(setup),
                         ParseParams(info.params(), nlohmann::json::object(), 3, "t", "c"));
    Eigen::VectorXd q = StateAt(3, 0, 0.0), ref = StateAt(3, 0, 1.0), acc = StateAt(3, 0, 2.0);
    ctl->Reset(q);
    const EvaluationCounts before = nominal->counts();
    ControlInput in;
    in.q_meas = &q;
    in.q_ref = &ref;
    in.qd_ref = &ref;  // a moving reference for PD+'s feedforward
    in.qdd_ref = &acc;
    Eigen::VectorXd tau(3);
    const long ticks = 50;
    for (long k = 1; k <= ticks; ++k) {
      in.t = k * 1e-3;
      q = StateAt(3, static_cast<int>(k), 0.0);
      ctl->Update(in, tau);
    }
    ExpectAtMostOneEvaluationPerTick(before, nominal->counts(), ticks, info.name);
  }
}

// er3_table2: PD+ and the momentum observer both evaluate at q_meas and share the evaluator;
// the two third-order observers each evaluate at their own estimate. Three placements of the
// arm per tick (and one factorisation per third-order observer), for four plugins.
TEST(NominalDynamics, Er3Table2ThreePlacementsPerTick) {
  PreparedRun run =
      PrepareRun(LoadScenario(kRoot + "/scenarios/er3_table2.json",
                              {"duration=0.2", "metrics.from=0"}, RegisteredStudyCatalog()));
  ASSERT_EQ(run.evaluators.size(), 1u);  // every plugin uses the plant's model unscaled
  const EvaluationCounts before = run.evaluators[0]->counts();
  ExecuteRun(run);
  const EvaluationCounts after = run.evaluators[0]->counts();
  const long ticks = run.steps / run.scenario.control_period_steps;
  EXPECT_LE(after.positions - before.positions, 3 * ticks + 1);  // + the momentum's Reset
  EXPECT_GE(after.positions - before.positions, 3 * ticks - 2);  // observers start at q_meas0
  EXPECT_LE(after.factorisations - before.factorisations, 2 * ticks);
  EXPECT_LE(after.biases - before.biases, 4 * ticks);
}

}  // namespace
}  // namespace armbench::test_nominal_dynamics
