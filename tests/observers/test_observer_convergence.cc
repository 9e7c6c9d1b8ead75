// SPDX-License-Identifier: MIT
// Closed-loop-free convergence of the three torque observers on MuJoCo plants whose model the
// observers know exactly (observer nominal = plant MJCF and plant friction), no noise, driven
// by a smooth known torque tau_i(t) = b_i + a_i sin(w_i t).
//
// Simulation and one-sample alignment. Sample k: d->ctrl = tau(t_k) is held over the step
// t_k -> t_{k+1} (mj_step, Euler, Ts = 1 ms); the observer then gets q_meas = d->qpos = q(t_{k+1})
// and tau_applied = tau(t_k) (the torque applied over the last period), and its outputs are
// compared with tau(t_k) and with the true velocity d->qvel = v(t_{k+1}). MuJoCo's Euler is
// semi-implicit (v_{k+1} = v_k + Ts a_k, q_{k+1} = q_k + Ts v_{k+1}) while the observers are
// explicit Euler, so a tracking estimate sits up to one or two samples ahead or behind; this
// alignment ambiguity is Ts max|dtau/dt| in torque and Ts max|qdd| in velocity and is part of
// every bound below.
//
// Plant friction: eq. (2) with f_c = 0 is applied explicitly, qfrc_applied = -f(v_k) at the start
// of each step, so the plant is the continuous model (MuJoCo's Euler would integrate MJCF
// damping implicitly, a small mismatch of order Ts f_v / M). Coulomb friction is left out
// here: near velocity reversals sgn(th2~) and sgn(v) disagree for a few samples, a model-free
// disturbance 2 f_c / M that would have to be added to every band.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "model/arm_model.h"
#include "model/friction.h"
#include "model/nominal_dynamics.h"
#include "observers/registry.h"

namespace armbench::test_observer_convergence {
namespace {

constexpr double kTs = 1e-3;

// Pendulum: hinge about y, mass m at (0, 0, -l), M = m l^2 + Iyy + armature = 0.102 kg m^2.
const char* kPendulumXml = R"(<mujoco model="pendulum">
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <worldbody>
    <body name="link">
      <joint name="j1" type="hinge" axis="0 1 0" armature="0.01"/>
      <inertial pos="0 0 -0.3" mass="1" diaginertia="0.002 0.002 0.002"/>
    </body>
  </worldbody>
  <actuator><motor joint="j1"/></actuator>
</mujoco>)";

// Double pendulum (both hinges about y): coupled inertia, Coriolis and gravity.
const char* kDoubleXml = R"(<mujoco model="double">
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <worldbody>
    <body name="l1">
      <joint name="j1" type="hinge" axis="0 1 0" armature="0.03"/>
      <inertial pos="0.05 0 -0.25" mass="1.5" diaginertia="0.01 0.012 0.003"/>
      <body name="l2" pos="0 0 -0.5">
        <joint name="j2" type="hinge" axis="0 1 0" armature="0.02"/>
        <inertial pos="0 0 -0.2" mass="0.8" diaginertia="0.004 0.005 0.001"/>
      </body>
    </body>
  </worldbody>
  <actuator><motor joint="j1"/><motor joint="j2"/></actuator>
</mujoco>)";

FrictionParams SmoothFriction(int n) {
  FrictionParams f = FrictionParams::Zero(n);
  f.viscous.setConstant(0.05);
  f.offset.setConstant(0.02);
  return f;
}

// tau_i(t) = b_i + a_i sin(w_i t).
struct Drive {
  Eigen::VectorXd b, a, w;
  Eigen::VectorXd Tau(double t) const { return b + a.cwiseProduct((w * t).array().sin().matrix()); }
  double MaxTauDot(int i) const { return a[i] * w[i]; }
};

Drive PendulumDrive() {
  return {Eigen::VectorXd::Constant(1, 0.5), Eigen::VectorXd::Constant(1, 1.0),
          Eigen::VectorXd::Constant(1, M_PI)};
}

Drive DoubleDrive() {
  Drive d{Eigen::VectorXd(2), Eigen::VectorXd(2), Eigen::VectorXd(2)};
  d.b << 0.5, -0.2;
  d.a << 1.0, 0.4;
  d.w << 2 * M_PI * 0.4, 2 * M_PI * 0.7;
  return d;
}

// Sample k of a run: everything at t = (k + 1) Ts, with tau the torque held over the step
// that led there.
struct Trace {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q, v, tau, tau_hat, qd_hat;
  std::vector<Eigen::VectorXd> bias_f;  // C(q, v) v + G(q) + f(v) of the plant at t
  std::vector<Eigen::MatrixXd> M;       // M(q) of the plant at t
  int Size() const { return static_cast<int>(t.size()); }
};

Trace Simulate(const std::string& xml, const std::string& kind, const nlohmann::json& params,
               const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, const Drive& drive,
               double duration) {
  MjModelPtr plant = LoadMjcfString(xml);
  MjDataPtr d(mj_makeData(plant.get()));
  const int n = plant->nv;
  const FrictionParams friction = SmoothFriction(n);
  const ObserverInfo* info = FindObserver(kind);
  PluginSetup setup;
  setup.layout = ResolveArm(plant.get(), "test");
  setup.n = n;
  setup.dt = kTs;
  setup.nominal = std::make_unique<NominalDynamics>(LoadMjcfString(xml), friction);
  auto obs = info->make(std::move(setup),
                        ParseParams(info->params(), params, n, "test.json", "observers[0]"));
  NominalDynamics truth(LoadMjcfString(xml), friction);

  for (int i = 0; i < n; ++i) d->qpos[i] = q0[i], d->qvel[i] = v0[i];
  obs->Reset(q0);
  Trace tr;
  Eigen::VectorXd q(n), tau(n), vel(n), f(n), bias_f(n);
  Eigen::MatrixXd M(n, n);
  const int steps = static_cast<int>(std::lround(duration / kTs));
  for (int k = 0; k < steps; ++k) {
    tau = drive.Tau(k * kTs);
    for (int i = 0; i < n; ++i) vel[i] = d->qvel[i];
    FrictionTorque(friction, vel, f);
    for (int i = 0; i < n; ++i) {
      d->ctrl[i] = tau[i];
      d->qfrc_applied[i] = -f[i];
    }
    mj_step(plant.get(), d.get());
    for (int i = 0; i < n; ++i) q[i] = d->qpos[i], vel[i] = d->qvel[i];
    ObserverInput in;
    in.t = (k + 1) * kTs;
    in.q_meas = &q;
    in.tau_applied = &tau;
    obs->Update(in);
    truth.MassMatrix(q, M);
    truth.Bias(q, vel, bias_f);
    truth.Friction(vel, f);
    bias_f += f;
    tr.t.push_back(in.t);
    tr.q.push_back(q);
    tr.v.push_back(vel);
    tr.tau.push_back(tau);
    tr.tau_hat.push_back(obs->TauHat());
    tr.qd_hat.push_back(obs->QdHat());
    tr.M.push_back(M);
    tr.bias_f.push_back(bias_f);
  }
  return tr;
}

// max over samples with t in [t0, t1] of |f(k)|.
double MaxOver(const Trace& tr, double t0, double t1, const std::function<double(int)>& f) {
  double m = 0;
  for (int k = 0; k < tr.Size(); ++k)
    if (tr.t[k] >= t0 - 1e-12 && tr.t[k] <= t1 + 1e-12) m = std::max(m, std::fabs(f(k)));
  return m;
}

// Time just after the last sample at which |f(k)| > bound (0 if never).
double LastExit(const Trace& tr, double bound, const std::function<double(int)>& f) {
  double t = 0;
  for (int k = 0; k < tr.Size(); ++k)
    if (std::fabs(f(k)) > bound) t = tr.t[k];
  return t;
}

// max_k |x_{k+1} - x_k| / Ts of component i of a per-sample quantity.
double MaxRate(const Trace& tr, const std::function<double(int)>& x) {
  double m = 0;
  for (int k = 0; k + 1 < tr.Size(); ++k) m = std::max(m, std::fabs(x(k + 1) - x(k)) / kTs);
  return m;
}

// ---------------------------------------------------------------- STSMO, eq. (5)
//
// Band. In the discrete sliding mode sgn(e1) alternates nearly every sample (period-2 relay
// oscillation), so th3~_j walks on the lattice th3~(0) + k3 Ts Z and toggles between two
// adjacent points; when theta3_j drifts across a lattice point the pair shifts, and e1 reacts to
// e3 only after two integrations, so runs of 2-3 equal signs occur: |e3_j| <~ 2 k3 Ts, plus the
// drift of theta3 over such a run, 3 Ts max|theta3_j'|. With tau_hat = M th3~ and the
// alignment term:
//   B_i = sum_j max|M_ij| (2 k3 Ts + 3 Ts max|theta3_j'|) + Ts max|tau_i'|,
// asserted with a safety factor 1.5 (pendulum: B = 0.102 (3.6 + 0.09) + 0.003 = 0.379 N m).
// The velocity band follows from the e1 chatter: if e1 alternates +-eps, the th1~ line of
// eq. (5) gives 2 eps = Ts k1 eps^{2/3}, eps = (k1 Ts / 2)^3 (1.6e-5 rad), and th2~ then
// receives +-Ts k2 eps^{1/3} = +-k1 k2 Ts^2 / 2 (0.0175 rad/s) per sample; the e3 band
// integrated over one sample adds 2 k3 Ts^2 (0.0036 rad/s):
//   Bv = k1 k2 Ts^2 / 2 + 2 k3 Ts^2 + Ts max|qdd|   (safety factor 1.5).
// Convergence time. Starting from e1 = 0, e2_0 = v(0) (th2~ = 0), e3_0 = theta3(0) + gbar(0):
// e1 first settles on k1 |e1|^{2/3} = |e2| (fast), then e2' = -k2 sig^{1/3}(e1) =
// -k2 sqrt(|e2| / k1) sgn(e2) brings e2 to zero in T1 = 2 sqrt(k1 |e2_0|) / k2 (the
// second-order super-twisting reaching time). Meanwhile th3~ winds up by at most k3 T1 in one
// direction, which it unwinds at the rate k3 after e1 changes sign, in at most T1 + |e3_0| / k3:
//   T_conv = 2 T1 + |e3_0| / k3   (pendulum, v0 = 2 rad/s: T1 = 28.6 ms, T_conv = 63 ms).
// Homogeneity (weights 3, 2, 1, degree -1) gives the same sqrt(|e2_0|) scaling; measured
// settling times for v0 = 0.5 ... 4 rad/s were 45-60 % of T_conv.

struct StsmoBounds {
  Eigen::VectorXd band, band_v;
  double t_conv = 0;
};

StsmoBounds DeriveStsmoBounds(const std::string& xml, const Trace& tr, const Drive& drive,
                              const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) {
  const double k1 = 50, k2 = 700, k3 = 1800;
  const int n = static_cast<int>(q0.size());
  Eigen::MatrixXd max_abs_m = Eigen::MatrixXd::Zero(n, n);
  for (const auto& M : tr.M) max_abs_m = max_abs_m.cwiseMax(M.cwiseAbs());
  StsmoBounds b;
  b.band.setZero(n);
  b.band_v.setZero(n);
  Eigen::VectorXd theta3_rate(n);
  for (int j = 0; j < n; ++j)
    theta3_rate[j] = MaxRate(tr, [&](int k) { return tr.M[k].llt().solve(tr.tau[k])[j]; });
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      b.band[i] += max_abs_m(i, j) * (2 * k3 * kTs + 3 * kTs * theta3_rate[j]);
    b.band[i] += kTs * drive.MaxTauDot(i);
    const double max_qdd = MaxRate(tr, [&](int k) { return tr.v[k][i]; });
    b.band_v[i] = k1 * k2 * kTs * kTs / 2 + 2 * k3 * kTs * kTs + kTs * max_qdd;
  }
  // Initial errors: theta3(0) = M(q0)^-1 tau(0); gbar(0) = g(q0, v0) - g(q0, 0).
  NominalDynamics nom(LoadMjcfString(xml), SmoothFriction(n));
  Eigen::VectorXd g_true(n), g_obs(n), zero = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd M0(n, n);
  nom.FreeAcceleration(q0, v0, g_true, &M0);
  nom.FreeAcceleration(q0, zero, g_obs);
  const Eigen::VectorXd theta3_0 = M0.llt().solve(drive.Tau(0));
  for (int j = 0; j < n; ++j) {
    const double t1 = 2 * std::sqrt(k1 * std::fabs(v0[j])) / k2;
    const double e3_0 = std::fabs(theta3_0[j]) + std::fabs(g_true[j] - g_obs[j]);
    b.t_conv = std::max(b.t_conv, 2 * t1 + e3_0 / k3);
  }
  return b;
}

void CheckStsmo(const std::string& xml, const Drive& drive, const Eigen::VectorXd& q0,
                const Eigen::VectorXd& v0, double duration, const char* label) {
  const Trace tr = Simulate(xml, "stsmo", nlohmann::json::object(), q0, v0, drive, duration);
  const StsmoBounds b = DeriveStsmoBounds(xml, tr, drive, q0, v0);
  const double safety = 1.5, k3_ts = 1800 * kTs;
  for (int i = 0; i < static_cast<int>(q0.size()); ++i) {
    SCOPED_TRACE(std::string(label) + " joint " + std::to_string(i));
    auto err = [&](int k) { return tr.tau_hat[k][i] - tr.tau[k][i]; };
    auto err_v = [&](int k) { return tr.qd_hat[k][i] - tr.v[k][i]; };
    // Assumption 1: the true velocity stays inside N = 10, so sat_N never clips the truth.
    const double max_v = MaxOver(tr, 0, duration, [&](int k) { return tr.v[k][i]; });
    ASSERT_LT(max_v, 10.0);
    const double t_settle = LastExit(tr, safety * b.band[i], err);
    const double t_settle_v = LastExit(tr, safety * b.band_v[i], err_v);
    const double after = MaxOver(tr, b.t_conv, duration, err);
    const double after_v = MaxOver(tr, b.t_conv, duration, err_v);
    const double tail = MaxOver(tr, duration - 1.0, duration, err);
    std::printf(
        "[measured] stsmo %s j%d: band %.4f (x1.5 = %.4f) N m, max|err| after T_conv "
        "%.4f (= %.2f M k3 Ts); max|v| %.2f; t_settle %.1f ms < T_conv %.1f ms; velocity band %.4f "
        "(x1.5 = %.4f), max|err_v| after T_conv %.4f rad/s, t_settle_v %.1f ms\n",
        label, i, b.band[i], safety * b.band[i], after, after / (tr.M[0](i, i) * k3_ts), max_v,
        1e3 * t_settle, 1e3 * b.t_conv, b.band_v[i], safety * b.band_v[i], after_v,
        1e3 * t_settle_v);
    EXPECT_LT(t_settle, b.t_conv);
    EXPECT_LE(after, safety * b.band[i]);
    EXPECT_LT(t_settle_v, b.t_conv);
    EXPECT_LE(after_v, safety * b.band_v[i]);
    // Not vacuous: the initial error lay outside the band, and the discrete sgn chatter of
    // size ~M k3 Ts is really there (the band is not an overestimate by orders of magnitude).
    EXPECT_GT(MaxOver(tr, 0, 0.01, err_v), safety * b.band_v[i]);
    EXPECT_GT(tail, 0.5 * tr.M[0](i, i) * k3_ts);
  }
  // The torque error of at least one joint started outside its band.
  bool left = false;
  for (int i = 0; i < static_cast<int>(q0.size()); ++i)
    left |= MaxOver(tr, 0, b.t_conv, [&](int k) { return tr.tau_hat[k][i] - tr.tau[k][i]; }) >
            safety * b.band[i];
  EXPECT_TRUE(left);
}

// The STSMO on the pendulum (v0 = 2 rad/s) enters the derived torque and velocity bands (x1.5)
// before T_conv and stays in them; the initial error lay outside and the chatter is real.
TEST(StsmoConvergence, PendulumIntoBand) {
  CheckStsmo(kPendulumXml, PendulumDrive(), Eigen::VectorXd::Constant(1, 0.3),
             Eigen::VectorXd::Constant(1, 2.0), 3.0, "pendulum");
}

// The STSMO on the coupled double pendulum: each joint enters the derived torque and velocity
// bands (x1.5) before T_conv and stays in them; the initial error lay outside.
TEST(StsmoConvergence, DoublePendulumIntoBand) {
  Eigen::VectorXd q0(2), v0(2);
  q0 << 0.2, -0.4;
  v0 << 1.5, -2.5;
  CheckStsmo(kDoubleXml, DoubleDrive(), q0, v0, 3.0, "double");
}

// ---------------------------------------------------------------- linear observer, eq. (40)
//
// With an exact model gbar ~ 0, the error obeys the linear dynamics (7) with exponents 1:
// E3(s) = S(s) Theta3(s), S(s) = s (s^2 + k1 s + k2) / (s^3 + k1 s^2 + k2 s + k3), poles
// -86, -157 +- 261j: the initial error decays asymptotically (slowest e^{-86 t}), and for
// tau = b + a sin(w t) on the pendulum (constant M) the steady torque error is
// a |S(jw)| ~ a w k2 / k3 (the observer's lag k2/k3 = 15 ms); it is not finite-time exact.
TEST(LinearConvergence, PendulumDecaysToLagError) {
  const Drive drive = PendulumDrive();
  const Trace tr =
      Simulate(kPendulumXml, "linear", nlohmann::json::object(), Eigen::VectorXd::Constant(1, 0.3),
               Eigen::VectorXd::Constant(1, 2.0), drive, 3.0);
  const double k1 = 400, k2 = 120000, k3 = 8000000, w = drive.w[0];
  const std::complex<double> s(0, w);
  const double lag_err =
      drive.a[0] * std::abs(s * (s * s + k1 * s + k2) / (s * s * s + k1 * s * s + k2 * s + k3));
  auto err = [&](int k) { return tr.tau_hat[k][0] - tr.tau[k][0]; };
  const double early = MaxOver(tr, 0, 0.05, err);
  const double mid = MaxOver(tr, 0.5, 1.0, err);
  const double late = MaxOver(tr, 2.0, 3.0, err);
  const double late_v = MaxOver(tr, 2.0, 3.0, [&](int k) { return tr.qd_hat[k][0] - tr.v[k][0]; });
  std::printf(
      "[measured] linear: max|err| [0,50ms] %.4f, [0.5,1] %.4f, [2,3] %.4f N m; "
      "predicted lag a|S(jw)| = %.4f; max|err_v| [2,3] %.4f rad/s\n",
      early, mid, late, lag_err, late_v);
  EXPECT_GT(early, 10 * late);     // the initial error (tau(0) = 0.5 N m, v0 = 2) decays
  EXPECT_LE(late, 1.2 * lag_err);  // ... down to the linear observer's lag error
  EXPECT_GE(late, 0.8 * lag_err);  // which really is the lag of eq. (40) (not a smaller one)
  EXPECT_LE(mid, 1.2 * lag_err);
  EXPECT_LT(late_v, 0.05);
}

// ---------------------------------------------------------------- momentum observer
//
// With an exact model, the residual input is p_f' - (tau_known + C^T v_f - G - f(v_f)), where
// p_f = M v_f uses the low-passed velocity v_f ~ v(t - T_f), T_f = 1 / (2 pi f_c): so
// p_f' ~ p'(t - T_f) and the input is tau - tau_known - T_f p'' (to first order). The sample
// alignment adds Ts (max|tau'| + max|h'|), h = C v + G + f: the plant step used tau_k and
// h(q_k, v_k), the observer evaluates h at q_{k+1}. Through the first-order lag K_O / (s + K_O):
//   false: |tau_hat - tau| <= max|tau'| / K_O + Ts (max|tau'| + max|h'|) + T_f max|p''|
//                             + |tau(0)| e^{-5}
//   true:  |tau_hat - tau| <= Ts (max|tau'| + max|h'|) + T_f max|p''|
// after 5 / K_O, asserted with a safety factor 2 (p'' and h' are measured from the trace as
// differences of M(q) v and h). The filtered finite-difference velocity: the finite difference of
// MuJoCo's semi-implicit Euler position is exactly v_{k+1}, so |v_f - v| <= T_f max|qdd|.
// The runs start at rest: an unknown initial velocity v0 would enter r as an impulse
// K_O M v0 (p(0) is taken with v = 0) that decays as e^{-K_O t}.
void CheckMomentum(const std::string& xml, const Drive& drive, const Eigen::VectorXd& q0,
                   const char* label) {
  const double ko = 100, fc_hz = 50, tf = 1 / (2 * M_PI * fc_hz), duration = 2.0, safety = 2;
  const int n = static_cast<int>(q0.size());
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(n);
  for (bool use_cmd : {false, true}) {
    const Trace tr = Simulate(xml, "momentum", {{"use_tau_cmd", use_cmd}}, q0, v0, drive, duration);
    for (int i = 0; i < n; ++i) {
      SCOPED_TRACE(std::string(label) + (use_cmd ? " use_tau_cmd" : " angles only") + " joint " +
                   std::to_string(i));
      auto p = [&](int k) { return (tr.M[k] * tr.v[k])[i]; };
      double max_pdd = 0;
      for (int k = 1; k + 1 < tr.Size(); ++k)
        max_pdd = std::max(max_pdd, std::fabs(p(k + 1) - 2 * p(k) + p(k - 1)) / (kTs * kTs));
      const double max_qdd = MaxRate(tr, [&](int k) { return tr.v[k][i]; });
      const double max_hd = MaxRate(tr, [&](int k) { return tr.bias_f[k][i]; });
      const double bound =
          (use_cmd ? 0.0 : drive.MaxTauDot(i) / ko + std::fabs(drive.Tau(0)[i]) * std::exp(-5.0)) +
          kTs * (drive.MaxTauDot(i) + max_hd) + tf * max_pdd;
      auto err = [&](int k) { return tr.tau_hat[k][i] - tr.tau[k][i]; };
      auto err_v = [&](int k) { return tr.qd_hat[k][i] - tr.v[k][i]; };
      const double first = std::fabs(err(0));
      const double after = MaxOver(tr, 5 / ko, duration, err);
      const double after_v = MaxOver(tr, 5 / ko, duration, err_v);
      std::printf(
          "[measured] momentum %s %s j%d: |err| at first sample %.4f, max|err| after "
          "5/K_O %.4f N m (bound %.4f, x2 = %.4f); max|err_v| %.4f rad/s (bound %.4f)\n",
          label, use_cmd ? "use_tau_cmd" : "angles-only", i, first, after, bound, safety * bound,
          after_v, tf * max_qdd);
      EXPECT_LE(after, safety * bound);
      EXPECT_LE(after_v, 1.01 * tf * max_qdd + 1e-9);
      if (!use_cmd) {
        // Not vacuous: the residual starts at 0, i.e. the error starts at ~|tau(0)|.
        EXPECT_GT(first, 0.8 * std::fabs(drive.Tau(0)[i]));
      }
    }
  }
}

// The momentum observer on the pendulum, with and without the commanded torque: after 5 / K_O
// the torque error is within twice the first-order-lag bound above and the velocity within
// T_f max|qdd|.
TEST(MomentumConvergence, PendulumFirstOrderLag) {
  CheckMomentum(kPendulumXml, PendulumDrive(), Eigen::VectorXd::Constant(1, 0.3), "pendulum");
}

// The same first-order-lag bounds on the coupled double pendulum. With the M_dot v term (hence
// C^T v) removed from the integrand, this test measured errors of 0.16-0.21 N m against bounds
// x2 of 0.026-0.12 N m, so it checks the coupled terms.
TEST(MomentumConvergence, DoublePendulumFirstOrderLag) {
  Eigen::VectorXd q0(2);
  q0 << 0.2, -0.4;
  CheckMomentum(kDoubleXml, DoubleDrive(), q0, "double");
}

}  // namespace
}  // namespace armbench::test_observer_convergence
