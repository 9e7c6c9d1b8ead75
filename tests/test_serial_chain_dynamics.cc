// The fixed-structure serial-chain recursions (model/serial_chain_dynamics.h) against MuJoCo's
// own stages on both arms, at states spread over the joint ranges and at speed: M, the bias
// C qd + G, and M^-1 y agree to 1e-13 relative (rounding, not bits: the sums run in another
// order). A model that is not a serial chain of hinges is refused.
#include <gtest/gtest.h>
#include "build_info.h"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <random>

#include "model/model_cache.h"
#include "model/rigid_body_evaluator.h"

namespace armbench {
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

void ExpectAgreesWithMujoco(const std::string& name) {
  MjModelPtr full = LoadMjcf(kRoot + "/models/" + name + ".xml", "test");
  ASSERT_TRUE(SerialChainDynamics::Applies(full.get()));
  EXPECT_EQ(PreferredBackend(full.get()), RigidBodyBackend::kSerialChain);
  StripToDynamics(full.get());
  std::shared_ptr<const mjModel> m(std::move(full));
  RigidBodyEvaluator mujoco(m, RigidBodyBackend::kMujoco);
  RigidBodyEvaluator chain(m, RigidBodyBackend::kSerialChain);
  const int n = m->nv;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst_m = 0, worst_bias = 0, worst_gravity = 0, worst_solve = 0;
  for (int sample = 0; sample < 500; ++sample) {
    std::vector<double> q(n), qd(n), zero(n, 0.0), y(n), x_ref(n), x(n);
    for (int i = 0; i < n; ++i) {
      const double lo = m->jnt_limited[i] ? m->jnt_range[2 * i] : -M_PI;
      const double hi = m->jnt_limited[i] ? m->jnt_range[2 * i + 1] : M_PI;
      q[i] = lo + (hi - lo) * unit(rng);
      qd[i] = (unit(rng) - 0.5) * 6.0;  // up to 3 rad/s per joint
      y[i] = (unit(rng) - 0.5) * 100.0;
    }
    for (RigidBodyEvaluator* e : {&mujoco, &chain}) {
      e->AtPosition(q.data());
      e->EnsureFactor();
    }
    const double* M_ref = mujoco.DenseM();
    worst_m = std::max(worst_m, MaxAbsDiff(chain.DenseM(), M_ref, n * n) / MaxAbs(M_ref, n * n));
    mujoco.SolveM(y.data(), x_ref.data());
    chain.SolveM(y.data(), x.data());
    worst_solve =
        std::max(worst_solve, MaxAbsDiff(x.data(), x_ref.data(), n) / MaxAbs(x_ref.data(), n));
    for (RigidBodyEvaluator* e : {&mujoco, &chain}) {
      e->AtVelocity(zero.data());
      e->EnsureBias();
    }
    worst_gravity = std::max(worst_gravity,
                             MaxAbsDiff(chain.bias(), mujoco.bias(), n) / MaxAbs(mujoco.bias(), n));
    for (RigidBodyEvaluator* e : {&mujoco, &chain}) {
      e->AtVelocity(qd.data());
      e->EnsureBias();
    }
    worst_bias =
        std::max(worst_bias, MaxAbsDiff(chain.bias(), mujoco.bias(), n) / MaxAbs(mujoco.bias(), n));
  }
  EXPECT_LT(worst_m, 1e-13) << name;
  EXPECT_LT(worst_gravity, 1e-13) << name;
  EXPECT_LT(worst_bias, 1e-13) << name;
  EXPECT_LT(worst_solve, 1e-13) << name;
  std::printf("%s: worst relative difference to MuJoCo: M %.2e, G %.2e, bias %.2e, M^-1 y %.2e\n",
              name.c_str(), worst_m, worst_gravity, worst_bias, worst_solve);
  // Counted like MuJoCo's stages: 500 placements, inertias and factorisations, 1000 biases.
  EXPECT_EQ(chain.counts().positions, 500);
  EXPECT_EQ(chain.counts().inertias, 500);
  EXPECT_EQ(chain.counts().factorisations, 500);
  EXPECT_EQ(chain.counts().biases, 1000);
}

TEST(SerialChainDynamics, Er3AgreesWithMujocoToRounding) { ExpectAgreesWithMujoco("er3"); }
TEST(SerialChainDynamics, Arm3AgreesWithMujocoToRounding) { ExpectAgreesWithMujoco("arm3"); }

TEST(SerialChainDynamics, RefusesABranchedTree) {
  MjModelPtr m = LoadMjcf(kRoot + "/models/er3.xml", "test");
  m->body_parentid[3] = 1;  // link3 hanging from link1: a tree, not a chain
  EXPECT_FALSE(SerialChainDynamics::Applies(m.get()));
  EXPECT_EQ(PreferredBackend(m.get()), RigidBodyBackend::kMujoco);
}

}  // namespace
}  // namespace armbench
