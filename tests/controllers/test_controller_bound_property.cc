// SPDX-License-Identifier: MIT
// Property: the SOFPD+S torque never exceeds its a-priori bound, eq. (22), whatever the
// set-point and the initial state, with the plant's actuator limits on or off. The bounded
// Tanh/Sat laws (SOFPD+, SOPD+, SOPD+S) are checked against the same bound with their own
// synchronization gains (ke = 0 without synchronization).
#include <gtest/gtest.h>
#include "build_info.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "controllers/output_feedback_pd.h"
#include "controllers/registry.h"
#include "math/synchronization.h"
#include "model/arm_model.h"
#include "model/gravity_bound.h"
#include "model/nominal_dynamics.h"

namespace armbench::test_controller_bound_property {
namespace {

using nlohmann::json;

// The paper's 3-DOF arm; tests run from the repository root.
MjModelPtr LoadArm() {
  return LoadMjcf(std::string(ARMBENCH_SOURCE_DIR) + "/models/arm3.xml", "test");
}

// kappa_g_i = sup_q |g_i(q)| (Property 3, eq. (8)), by the same search the reports use.
Eigen::VectorXd GravityBound(NominalDynamics& nd) { return GravityBounds(nd, 25); }

struct Stats {
  double worst_margin = 1e300;         // min over ticks, joints of bound_i - |tau_i|
  double max_ratio = 0;                // max of |tau_i - g_i| / (bound_i - kappa_g_i)
  double max_gravity_excess = -1e300;  // max of |g_i(q)| - kappa_g_i seen on the path
  bool condition23 = false;            // gains satisfy eq. (23) for the model's tau_max
};

// Runs `cases` random set-points and initial states (q, qdot, q_c) for 1000 ticks each and
// checks |tau_i| <= bound_i on every tick.
Stats RunCases(const std::string& kind, const json& params, int cases, bool ctrl_limited,
               uint64_t seed) {
  MjModelPtr plant = LoadArm();
  const int n = plant->nv;
  EXPECT_EQ(n, 3);
  const ArmLayout layout = ResolveArm(plant.get(), "test");  // tau_max from the model's limits
  for (int a = 0; a < plant->nu; ++a) plant->actuator_ctrllimited[a] = ctrl_limited ? 1 : 0;
  MjDataPtr d(mj_makeData(plant.get()));

  PluginSetup setup;
  setup.n = n;
  setup.dt = plant->opt.timestep;
  setup.layout = layout;
  setup.nominal = std::make_unique<NominalDynamics>(LoadArm(), FrictionParams::Zero(n));
  const ControllerInfo* info = FindController(kind);
  const ParamValues p = ParseParams(info->params(), params, n, "test", "controller");
  std::unique_ptr<Controller> ctrl = info->make(std::move(setup), p);
  auto& ofpd = dynamic_cast<OutputFeedbackPd&>(*ctrl);
  const OutputFeedbackPdLaw& law = ofpd.law();

  NominalDynamics gravity_model(LoadArm(), FrictionParams::Zero(n));
  const Eigen::VectorXd kappa = GravityBound(gravity_model);
  const Eigen::VectorXd bound = TorqueBound(kappa, law.kp, law.kd, law.ke, law.lambda);
  Stats s;
  s.condition23 = GainConditionHolds(kappa, law.kp, law.kd, law.ke, law.lambda, layout.tau_max);

  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> angle(-2 * M_PI, 2 * M_PI), speed(-3, 3), qc(-150, 150);
  Eigen::VectorXd q_d(n), q(n), qc0(n), tau(n), g(n);
  ControlInput in;
  in.q_ref = &q_d;
  in.q_meas = &q;
  for (int c = 0; c < cases; ++c) {
    mj_resetData(plant.get(), d.get());
    for (int i = 0; i < n; ++i) {
      q_d[i] = angle(rng);
      d->qpos[i] = q[i] = angle(rng);
      d->qvel[i] = speed(rng);
      qc0[i] = qc(rng);  // v(0) = q_c(0) + B q(0) then spans saturated and linear ranges
    }
    ctrl->Reset(q);
    ofpd.SetFilterState(qc0);
    for (int k = 0; k < 1000; ++k) {
      for (int i = 0; i < n; ++i) q[i] = d->qpos[i];
      in.t = d->time;
      ctrl->Update(in, tau);
      gravity_model.Gravity(q, g);
      for (int i = 0; i < n; ++i) {
        if (!(std::fabs(tau[i]) <= bound[i] + 1e-12)) {
          ADD_FAILURE() << kind << " case " << c << " tick " << k << " joint " << i << ": |tau| "
                        << std::fabs(tau[i]) << " > bound " << bound[i];
          return s;
        }
        s.worst_margin = std::min(s.worst_margin, bound[i] - std::fabs(tau[i]));
        s.max_ratio = std::max(s.max_ratio, std::fabs(tau[i] - g[i]) / (bound[i] - kappa[i]));
        s.max_gravity_excess = std::max(s.max_gravity_excess, std::fabs(g[i]) - kappa[i]);
        d->ctrl[layout.actuator_of_joint[i]] = tau[i];
      }
      mj_step(plant.get(), d.get());
      if (ctrl_limited && s.condition23) {  // (22) <= tau_max: the plant's clamp never acts
        for (int i = 0; i < n; ++i) {
          if (d->actuator_force[layout.actuator_of_joint[i]] != tau[i]) {
            ADD_FAILURE() << kind << " case " << c << " tick " << k << ": clamped joint " << i;
            return s;
          }
        }
      }
    }
  }
  std::printf(
      "%s %s limits %s: kappa_g = [%.4f %.4f %.4f], bound = [%.4f %.4f %.4f], "
      "worst margin %.3e, max |tau - g| / (bound - kappa_g) = %.6f, "
      "max |g| - kappa_g on path %.3e, condition (23) %s\n",
      kind.c_str(), params.dump().c_str(), ctrl_limited ? "on" : "off", kappa[0], kappa[1],
      kappa[2], bound[0], bound[1], bound[2], s.worst_margin, s.max_ratio, s.max_gravity_excess,
      s.condition23 ? "holds" : "fails");
  return s;
}

void ExpectMeaningful(const Stats& s) {
  EXPECT_GE(s.worst_margin, -1e-12);
  // The random states drive the shaped terms close to their joint maximum, so the bound is
  // nearly reached: the check is not vacuous.
  EXPECT_GT(s.max_ratio, 0.9);
  EXPECT_LE(s.max_ratio, 1.0 + 1e-12);
  // kappa_g from the grid is not below any gravity met on the way.
  EXPECT_LE(s.max_gravity_excess, 1e-9);
}

// SOFPD+S with the paper's gains, plant limits on, 200 random set-points and states x 1000
// ticks: |tau_i| <= bound (22) on every tick, the bound nearly reached (max ratio > 0.9),
// condition (23) holds and the plant's clamp never acts.
TEST(ControllerBoundProperty, SofpdSWithinEq22LimitsOn) {
  const Stats s = RunCases("sofpd_s", json::object(), 200, true, 20230601);
  ExpectMeaningful(s);
  EXPECT_TRUE(s.condition23);  // the paper's gains fit tau_max = [50 30 30] on its arm
}

// SOFPD+S, plant limits off, 200 random cases x 1000 ticks: |tau_i| <= bound (22) on every
// tick, and the bound is nearly reached (max ratio > 0.9), so the check is not vacuous.
TEST(ControllerBoundProperty, SofpdSWithinEq22LimitsOff) {
  ExpectMeaningful(RunCases("sofpd_s", json::object(), 200, false, 20230602));
}

// SOFPD+S with the Sat filter (Remark 2), 50 random cases x 1000 ticks: |tau_i| <= bound (22)
// on every tick, nearly reached (max ratio > 0.9).
TEST(ControllerBoundProperty, SofpdSSatFilterWithinEq22) {
  ExpectMeaningful(RunCases("sofpd_s", json{{"filter", "sat"}}, 50, false, 20230603));
}

// SOFPD+, SOPD+ and SOPD+S, 50 random cases x 1000 ticks each: |tau_i| <= bound (22) with
// their own synchronization gains (ke = 0 without), nearly reached (max ratio > 0.9).
TEST(ControllerBoundProperty, OtherLawsWithinEq22) {
  ExpectMeaningful(RunCases("sofpd", json::object(), 50, false, 20230604));
  ExpectMeaningful(RunCases("sopd", json::object(), 50, false, 20230605));
  ExpectMeaningful(RunCases("sopd_s", json::object(), 50, false, 20230606));
}

}  // namespace
}  // namespace armbench::test_controller_bound_property
