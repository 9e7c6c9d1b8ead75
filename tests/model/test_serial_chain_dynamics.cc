// SPDX-License-Identifier: MIT
// The fixed-structure serial-chain recursions (model/serial_chain_dynamics.h) against MuJoCo's
// own stages on every model in models/ that is a serial chain of hinges, at states spread over
// the joint ranges and at speed: M, the bias C qd + G, G alone (the gravity-only pass) and
// M^-1 y agree to 1e-13 relative (rounding, not bits: the sums run in another order). A model
// that is not such a chain is refused and falls back to MuJoCo's stages, bitwise.
#include <gtest/gtest.h>
#include "build_info.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "model/model_cache.h"
#include "model/rigid_body_evaluator.h"
#include "runner/runner.h"

namespace armbench::test_serial_chain_dynamics {
namespace {

const std::string kRoot = ARMBENCH_SOURCE_DIR;

double MaxAbs(const double* a, int n) {
  double m = 0;
  for (int i = 0; i < n; ++i) m = std::max(m, std::fabs(a[i]));
  return m;
}

double MaxAbsDiff(const double* a, const double* b, int n) {
  double m = 0;
  for (int i = 0; i < n; ++i) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

// Every MJCF in models/, by path.
std::vector<std::string> ModelFiles() {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(kRoot + "/models"))
    if (entry.path().extension() == ".xml") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

std::shared_ptr<const mjModel> DynamicsOnlyModel(MjModelPtr full) {
  StripToDynamics(full.get());
  return std::shared_ptr<const mjModel>(std::move(full));
}

// Random states over the joint ranges (or a full turn), up to 3 rad/s per joint.
struct State {
  std::vector<double> q, qd, y;
};
std::vector<State> RandomStates(const mjModel* m, int count) {
  const int n = m->nv;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<State> states(count);
  for (State& s : states) {
    s.q.resize(n), s.qd.resize(n), s.y.resize(n);
    for (int i = 0; i < n; ++i) {
      const double lo = m->jnt_limited[i] ? m->jnt_range[2 * i] : -M_PI;
      const double hi = m->jnt_limited[i] ? m->jnt_range[2 * i + 1] : M_PI;
      s.q[i] = lo + (hi - lo) * unit(rng);
      s.qd[i] = (unit(rng) - 0.5) * 6.0;
      s.y[i] = (unit(rng) - 0.5) * 100.0;
    }
  }
  return states;
}

void ExpectAgreesWithMujoco(const std::string& file) {
  std::shared_ptr<const mjModel> m = DynamicsOnlyModel(LoadMjcf(file, "test"));
  RigidBodyEvaluator mujoco(m, RigidBodyBackend::kMujoco);
  RigidBodyEvaluator chain(m, RigidBodyBackend::kSerialChain);
  const int n = m->nv;
  std::vector<double> zero(n, 0.0), x_ref(n), x(n), M_ref(n * n), M(n * n);
  double worst_m = 0, worst_bias = 0, worst_gravity = 0, worst_solve = 0;
  for (const State& s : RandomStates(m.get(), 500)) {
    for (RigidBodyEvaluator* e : {&mujoco, &chain}) {
      e->AtPosition(s.q.data());
      e->EnsureFactor();
    }
    mujoco.CopyM(M_ref.data());
    chain.CopyM(M.data());
    worst_m =
        std::max(worst_m, MaxAbsDiff(M.data(), M_ref.data(), n * n) / MaxAbs(M_ref.data(), n * n));
    mujoco.SolveM(s.y.data(), x_ref.data());
    chain.SolveM(s.y.data(), x.data());
    worst_solve =
        std::max(worst_solve, MaxAbsDiff(x.data(), x_ref.data(), n) / MaxAbs(x_ref.data(), n));
    for (RigidBodyEvaluator* e : {&mujoco, &chain}) {
      e->AtVelocity(zero.data());
      e->EnsureBias();
    }
    worst_gravity = std::max(worst_gravity,
                             MaxAbsDiff(chain.bias(), mujoco.bias(), n) / MaxAbs(mujoco.bias(), n));
    for (RigidBodyEvaluator* e : {&mujoco, &chain}) {
      e->AtVelocity(s.qd.data());
      e->EnsureBias();
    }
    worst_bias =
        std::max(worst_bias, MaxAbsDiff(chain.bias(), mujoco.bias(), n) / MaxAbs(mujoco.bias(), n));
  }
  EXPECT_LT(worst_m, 1e-13) << file;
  EXPECT_LT(worst_gravity, 1e-13) << file;
  EXPECT_LT(worst_bias, 1e-13) << file;
  EXPECT_LT(worst_solve, 1e-13) << file;
  std::printf("%s: worst relative difference to MuJoCo: M %.2e, G %.2e, bias %.2e, M^-1 y %.2e\n",
              file.c_str(), worst_m, worst_gravity, worst_bias, worst_solve);
  // Counted like MuJoCo's stages: 500 placements, inertias and factorisations, 1000 biases.
  EXPECT_EQ(chain.counts().positions, 500);
  EXPECT_EQ(chain.counts().inertias, 500);
  EXPECT_EQ(chain.counts().factorisations, 500);
  EXPECT_EQ(chain.counts().biases, 1000);
}

// On every hinge-chain model in models/ (at least er3 and arm3), M, G, C qd + G and M^-1 y of
// the recursions agree with MuJoCo's stages to 1e-13 relative at 500 states, with the same
// stage counts; a model that is no chain is given MuJoCo's backend.
TEST(SerialChainDynamics, AgreesWithMujoco) {
  int chains = 0;
  for (const std::string& file : ModelFiles()) {
    MjModelPtr m = LoadMjcf(file, "test");
    if (!SerialChainDynamics::Applies(m.get())) {
      EXPECT_EQ(PreferredBackend(m.get()), RigidBodyBackend::kMujoco) << file;
      continue;
    }
    EXPECT_EQ(PreferredBackend(m.get()), RigidBodyBackend::kSerialChain) << file;
    ExpectAgreesWithMujoco(file);
    ++chains;
  }
  // Both committed arms are hinge chains; a new model that is not one is still covered by
  // the fall-back test below.
  EXPECT_GE(chains, 2);
}

// The nominal model a run builds for er3 and for arm3 uses the serial-chain backend.
TEST(SerialChainDynamics, RunsUseRecursionsOnBothArms) {
  for (const char* name : {"er3", "arm3"}) {
    Scenario s;
    s.file = "test";
    s.model = kRoot + "/models/" + name + ".xml";
    MjModelPtr m = LoadMjcf(s.model, "test");
    s.n = m->nv;
    s.friction = FrictionParams::Zero(s.n);
    EvaluatorCache cache;
    BuildNominal(NominalConfig{}, s, cache);
    ASSERT_EQ(cache.size(), 1u);
    EXPECT_EQ(cache.begin()->second->backend(), RigidBodyBackend::kSerialChain) << name;
  }
}

// A branched tree (a second link hanging from the first) and a slide joint are not hinge
// chains: refused, and the evaluator the runner would build for them is MuJoCo's, whose
// answers are exactly those of MuJoCo's stages.
TEST(SerialChainDynamics, OthersFallBackBitwise) {
  const std::string tree = R"(<mujoco><worldbody>
    <body name="a"><joint type="hinge" axis="0 0 1"/><geom size="0.05" mass="1"/>
      <body name="b" pos="0.2 0 0"><joint type="hinge" axis="0 1 0"/>
        <geom size="0.05" pos="0.1 0 0" mass="0.5"/></body>
      <body name="c" pos="0 0.2 0"><joint type="hinge" axis="1 0 0"/>
        <geom size="0.05" pos="0 0.1 0" mass="0.7"/></body>
    </body></worldbody></mujoco>)";
  const std::string slide = R"(<mujoco><worldbody>
    <body name="a"><joint type="slide" axis="0 0 1"/><geom size="0.05" mass="1"/>
      <body name="b" pos="0.2 0 0"><joint type="hinge" axis="0 1 0"/>
        <geom size="0.05" pos="0.1 0 0" mass="0.5"/></body>
    </body></worldbody></mujoco>)";
  for (const std::string& xml : {tree, slide}) {
    MjModelPtr full = LoadMjcfString(xml);
    EXPECT_FALSE(SerialChainDynamics::Applies(full.get()));
    const RigidBodyBackend backend = PreferredBackend(full.get());
    EXPECT_EQ(backend, RigidBodyBackend::kMujoco);
    std::shared_ptr<const mjModel> m = DynamicsOnlyModel(std::move(full));
    RigidBodyEvaluator e(m, backend);
    EXPECT_EQ(e.backend(), RigidBodyBackend::kMujoco);
    MjDataPtr d(mj_makeData(m.get()));
    const int n = m->nv;
    std::vector<double> M(n * n), M_ref(n * n);
    for (const State& s : RandomStates(m.get(), 20)) {
      e.AtPosition(s.q.data());
      e.EnsureInertia();
      e.AtVelocity(s.qd.data());
      e.EnsureBias();
      e.CopyM(M.data());
      for (int i = 0; i < n; ++i) d->qpos[i] = s.q[i], d->qvel[i] = s.qd[i];
      mj_kinematics(m.get(), d.get());
      mj_comPos(m.get(), d.get());
      mj_crb(m.get(), d.get());
      mj_comVel(m.get(), d.get());
      mj_rne(m.get(), d.get(), 0, d->qfrc_bias);
      mj_fullM(m.get(), M_ref.data(), d->qM);
      EXPECT_EQ(0, std::memcmp(M.data(), M_ref.data(), sizeof(double) * n * n));
      EXPECT_EQ(0, std::memcmp(e.bias(), d->qfrc_bias, sizeof(double) * n));
    }
  }
}

// er3 with link3 re-parented to link1 (a tree) is no chain: refused, MuJoCo's backend.
TEST(SerialChainDynamics, RefusesABranchedEr3) {
  MjModelPtr m = LoadMjcf(kRoot + "/models/er3.xml", "test");
  m->body_parentid[3] = 1;  // link3 hanging from link1: a tree, not a chain
  EXPECT_FALSE(SerialChainDynamics::Applies(m.get()));
  EXPECT_EQ(PreferredBackend(m.get()), RigidBodyBackend::kMujoco);
}

}  // namespace
}  // namespace armbench::test_serial_chain_dynamics
