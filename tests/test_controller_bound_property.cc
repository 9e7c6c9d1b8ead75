// Property: the SOFPD+S torque never exceeds its a-priori bound, eq. (22), whatever the
// set-point and the initial state, with the plant's actuator limits on or off. The bounded
// Tanh/Sat laws (SOFPD+, SOPD+, SOPD+S) are checked against the same bound with their own
// synchronization gains (ke = 0 without synchronization).
#include <gtest/gtest.h>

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
#include "model/nominal_dynamics.h"

namespace armbench {
namespace {

using nlohmann::json;

// Used when models/arm3.xml (the paper's 3-DOF arm) is not there: same kind of arm, vertical
// joint 1, two pitch joints, the paper's damping D, tau_max = [50 30 30] as ctrlrange.
const char kInlineArm3[] = R"(<mujoco model="arm3_inline">
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <worldbody>
    <body name="l1"><joint name="j1" axis="0 0 1" damping="0.193"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.2" size="0.04" mass="1"/>
      <body name="l2" pos="0 0 0.2"><joint name="j2" axis="0 1 0" damping="0.852"/>
        <geom type="capsule" fromto="0 0 0 0.2 0 0" size="0.03" mass="0.5"/>
        <body name="l3" pos="0.2 0 0"><joint name="j3" axis="0 1 0" damping="1.524"/>
          <geom type="capsule" fromto="0 0 0 0.25 0 0" size="0.025" mass="0.8"/>
        </body></body></body>
  </worldbody>
  <actuator>
    <motor joint="j1" ctrllimited="true" ctrlrange="-50 50"/>
    <motor joint="j2" ctrllimited="true" ctrlrange="-30 30"/>
    <motor joint="j3" ctrllimited="true" ctrlrange="-30 30"/>
  </actuator></mujoco>)";

const char kArm3Path[] = "models/arm3.xml";  // tests run from the repository root

MjModelPtr LoadArm() {
  if (std::ifstream(kArm3Path).good()) return LoadMjcf(kArm3Path, "test");
  return LoadMjcfString(kInlineArm3);
}

// kappa_g_i = sup_q |g_i(q)| (Property 3, eq. (8)): a 25^3 grid over one turn of every joint,
// then, per joint, five rounds of a 9^3 grid shrinking around the best point so far.
Eigen::VectorXd GravityBound(NominalDynamics& nd) {
  const int n = nd.n();
  Eigen::VectorXd kappa = Eigen::VectorXd::Zero(n), g(n), q(n);
  std::vector<Eigen::VectorXd> best(n, Eigen::VectorXd::Zero(n));
  auto visit = [&](const Eigen::VectorXd& x) {
    nd.Gravity(x, g);
    for (int i = 0; i < n; ++i)
      if (std::fabs(g[i]) > kappa[i]) kappa[i] = std::fabs(g[i]), best[i] = x;
  };
  auto grid = [&](const Eigen::VectorXd& centre, double half, int m) {
    std::vector<int> idx(n, 0);
    while (true) {
      for (int j = 0; j < n; ++j) q[j] = centre[j] - half + 2.0 * half * idx[j] / (m - 1);
      visit(q);
      int j = 0;
      while (j < n && ++idx[j] == m) idx[j++] = 0;
      if (j == n) break;
    }
  };
  grid(Eigen::VectorXd::Zero(n), M_PI, 25);
  for (int i = 0; i < n; ++i) {
    double half = 2.0 * M_PI / 24;
    for (int round = 0; round < 5; ++round, half /= 4) grid(Eigen::VectorXd(best[i]), half, 9);
  }
  return kappa;
}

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

TEST(ControllerBoundProperty, SofpdSNeverExceedsEq22WithLimitsOn) {
  const Stats s = RunCases("sofpd_s", json::object(), 200, true, 20230601);
  ExpectMeaningful(s);
  EXPECT_TRUE(s.condition23);  // the paper's gains fit tau_max = [50 30 30] on its arm
}

TEST(ControllerBoundProperty, SofpdSNeverExceedsEq22WithLimitsOff) {
  ExpectMeaningful(RunCases("sofpd_s", json::object(), 200, false, 20230602));
}

TEST(ControllerBoundProperty, SofpdSWithSatFilterNeverExceedsEq22) {
  ExpectMeaningful(RunCases("sofpd_s", json{{"filter", "sat"}}, 50, false, 20230603));
}

TEST(ControllerBoundProperty, OtherSaturatedLawsStayInsideTheSameBound) {
  ExpectMeaningful(RunCases("sofpd", json::object(), 50, false, 20230604));
  ExpectMeaningful(RunCases("sopd", json::object(), 50, false, 20230605));
  ExpectMeaningful(RunCases("sopd_s", json::object(), 50, false, 20230606));
}

}  // namespace
}  // namespace armbench
