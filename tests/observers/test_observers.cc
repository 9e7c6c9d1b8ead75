// SPDX-License-Identifier: MIT
// Building blocks of the three torque observers (stsmo, linear, momentum): single steps against
// hand-computed values, the nonlinear functions at their edges, parameter validation, the
// registry, the discrete stability of the linear observer, and no allocation per Update.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <atomic>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "math/nonlinear.h"
#include "model/arm_model.h"
#include "model/nominal_dynamics.h"
#include "observers/registry.h"

#include "malloc_counter.h"
#include "registry_cases.h"

namespace armbench::test_observers {
namespace {

using ::testing::StartsWith;

constexpr double kTs = 1e-3;
constexpr double kGravity = 9.81;

// 1-DOF pendulum: hinge about y at the origin, mass m at (0, 0, -l) with rotational inertia
// Iyy about its centre, armature, joint damping. Hanging down at q = 0:
//   M = m l^2 + Iyy + armature,  G(q) = m g l sin q,  g(q, qd) = -(G(q) + f(qd)) / M,
//   f(qd) = f_c sgn(qd) + (f_v + damping) qd + f_b  (eq. (2) plus the MJCF damping).
struct Pendulum {
  double m = 1.3, l = 0.4, iyy = 0.02, armature = 0.05, damping = 0.03;
  double fc = 0.1, fv = 0.2, fb = 0.05;
  double M() const { return m * l * l + iyy + armature; }
  double Accel(double q, double qd) const {  // g(q, qd) of eq. (A.2)
    const double sg = (qd > 0) - (qd < 0);
    return -(m * kGravity * l * std::sin(q) + fc * sg + (fv + damping) * qd + fb) / M();
  }
  std::string Xml() const {
    char buf[1024];
    std::snprintf(buf, sizeof(buf), R"(<mujoco model="pendulum">
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <worldbody>
    <body name="link">
      <joint name="j1" type="hinge" axis="0 1 0" armature="%.17g" damping="%.17g"/>
      <inertial pos="0 0 %.17g" mass="%.17g" diaginertia="%.17g %.17g %.17g"/>
    </body>
  </worldbody>
  <actuator><motor joint="j1"/></actuator>
</mujoco>)",
                  armature, damping, -l, m, iyy, iyy, iyy);
    return buf;
  }
  FrictionParams Friction() const {
    return {Eigen::VectorXd::Constant(1, fc), Eigen::VectorXd::Constant(1, fv),
            Eigen::VectorXd::Constant(1, fb)};
  }
};

// 2-DOF planar double pendulum (both hinges about y): coupled M(q2), Coriolis, gravity.
const char* kDoubleXml = R"(<mujoco model="double">
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <worldbody>
    <body name="l1">
      <joint name="j1" type="hinge" axis="0 1 0" armature="0.03" damping="0.02"/>
      <inertial pos="0.05 0 -0.25" mass="1.5" diaginertia="0.01 0.012 0.003"/>
      <body name="l2" pos="0 0 -0.5">
        <joint name="j2" type="hinge" axis="0 1 0" armature="0.02" damping="0.01"/>
        <inertial pos="0 0 -0.2" mass="0.8" diaginertia="0.004 0.005 0.001"/>
      </body>
    </body>
  </worldbody>
  <actuator><motor joint="j1"/><motor joint="j2"/></actuator>
</mujoco>)";

FrictionParams DoubleFriction() {
  FrictionParams f = FrictionParams::Zero(2);
  f.coulomb << 0.3, 0.1;
  f.viscous << 0.4, 0.2;
  f.offset << 0.05, -0.02;
  return f;
}

std::unique_ptr<NominalDynamics> MakeNominal(const std::string& xml, const FrictionParams& f) {
  return std::make_unique<NominalDynamics>(LoadMjcfString(xml), f);
}

std::unique_ptr<Observer> MakeObserver(const std::string& kind, const std::string& xml,
                                       const FrictionParams& friction,
                                       const nlohmann::json& params) {
  const ObserverInfo* info = FindObserver(kind);
  ARMBENCH_DEMAND(info != nullptr);
  MjModelPtr model = LoadMjcfString(xml);
  PluginSetup setup;
  setup.layout = ResolveArm(model.get(), "test");
  setup.n = setup.layout.n;
  setup.dt = kTs;
  setup.nominal = MakeNominal(xml, friction);
  ParamValues values = ParseParams(info->params(), params, setup.n, "test.json", "observers[0]");
  return info->make(std::move(setup), values);
}

// Scalar sig / sat / sgn written independently of math/nonlinear.h.
double RefSgn(double x) { return x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0); }
double RefSig23(double x) { return std::copysign(std::cbrt(x * x), x) * (x != 0); }
double RefSig13(double x) { return std::cbrt(x); }
double RefSat(double x, double n) { return std::max(-n, std::min(n, x)); }

void ExpectRel(double actual, double expected, const char* what, int step) {
  EXPECT_NEAR(actual, expected, 1e-12 * std::max(1.0, std::fabs(expected)))
      << what << " at step " << step;
}

// ---------------------------------------------------------------- registry and parameters

// The registry is sorted by name without repeats, every entry is found by its name and has a
// parameter table and a factory, and an unknown or empty name finds nothing.
TEST(ObserverRegistry, SortedUniqueAndFindable) {
  const auto& reg = ObserverRegistry();
  std::set<std::string> names;
  for (size_t i = 0; i < reg.size(); ++i) {
    names.insert(reg[i].name);
    if (i > 0) {
      EXPECT_LT(std::string(reg[i - 1].name), std::string(reg[i].name));
    }
    EXPECT_EQ(FindObserver(reg[i].name), &reg[i]);
    EXPECT_NE(reg[i].params, nullptr);
    EXPECT_NE(reg[i].make, nullptr);
  }
  EXPECT_EQ(names.size(), reg.size());
  EXPECT_EQ(FindObserver("nope"), nullptr);
  EXPECT_EQ(FindObserver(""), nullptr);
}

std::string ParseError(const std::string& kind, const nlohmann::json& params, int n) {
  try {
    ParseParams(FindObserver(kind)->params(), params, n, "file.json", "observers[0]");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

// Without parameters each observer gets the paper's gains: STSMO k = (50, 700, 1800), linear
// k = (400, 1.2e5, 8e6), both N = 10; momentum K_O = 100, 50 Hz cut-off, angles only.
TEST(ObserverParams, DefaultsAreThePapersGains) {
  auto stsmo = ParseParams(FindObserver("stsmo")->params(), nlohmann::json::object(), 2, "f", "o");
  EXPECT_EQ(stsmo.Vector("k1"), Eigen::Vector2d(50, 50));
  EXPECT_EQ(stsmo.Vector("k2"), Eigen::Vector2d(700, 700));
  EXPECT_EQ(stsmo.Vector("k3"), Eigen::Vector2d(1800, 1800));
  EXPECT_EQ(stsmo.Number("N"), 10.0);
  auto lin = ParseParams(FindObserver("linear")->params(), nlohmann::json::object(), 2, "f", "o");
  EXPECT_EQ(lin.Vector("k1"), Eigen::Vector2d(400, 400));
  EXPECT_EQ(lin.Vector("k2"), Eigen::Vector2d(120000, 120000));
  EXPECT_EQ(lin.Vector("k3"), Eigen::Vector2d(8000000, 8000000));
  EXPECT_EQ(lin.Number("N"), 10.0);
  auto mom = ParseParams(FindObserver("momentum")->params(), nlohmann::json::object(), 2, "f", "o");
  EXPECT_EQ(mom.Vector("K_O"), Eigen::Vector2d(100, 100));
  EXPECT_EQ(mom.Number("velocity_cutoff_hz"), 50.0);
  EXPECT_FALSE(mom.Bool("use_tau_cmd"));
}

// A NaN, non-positive, wrong-length or unknown gain (or a non-boolean use_tau_cmd) is refused
// with one message naming the file, the field path (with the joint index) and what was expected.
TEST(ObserverParams, BadGainsRejectedWithFieldPath) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const char* kind : {"stsmo", "linear"}) {
    SCOPED_TRACE(kind);
    EXPECT_THAT(ParseError(kind, {{"k1", nan}}, 2),
                StartsWith("file.json: observers[0].k1: expected a number > 0, got "));
    EXPECT_EQ(ParseError(kind, {{"k2", -1}}, 2),
              "file.json: observers[0].k2: expected a number > 0, got -1");
    EXPECT_EQ(ParseError(kind, {{"k3", {1, 2, 3}}}, 2),
              "file.json: observers[0].k3: expected 2 values (one per joint) or one scalar, got 3");
    EXPECT_EQ(ParseError(kind, {{"k1", {1, -2}}}, 2),
              "file.json: observers[0].k1[1]: expected a number > 0, got -2");
    EXPECT_EQ(ParseError(kind, {{"k3", {1, nan}}}, 2)
                  .rfind("file.json: observers[0].k3[1]: expected a number > 0, got ", 0),
              0u);
    EXPECT_EQ(ParseError(kind, {{"N", 0}}, 2),
              "file.json: observers[0].N: expected a number > 0, got 0");
    EXPECT_THAT(ParseError(kind, {{"N", {1, 2}}}, 2), StartsWith("file.json: observers[0].N: "));
    EXPECT_EQ(ParseError(kind, {{"k4", 1}}, 2),
              "file.json: observers[0].k4: unknown field; expected one of: k1, k2, k3, N");
  }
  EXPECT_THAT(ParseError("momentum", {{"K_O", nan}}, 2),
              StartsWith("file.json: observers[0].K_O: expected a number > 0, got "));
  EXPECT_EQ(ParseError("momentum", {{"K_O", {100, 0}}}, 2),
            "file.json: observers[0].K_O[1]: expected a number > 0, got 0");
  EXPECT_EQ(ParseError("momentum", {{"K_O", {1, 2, 3}}}, 2),
            "file.json: observers[0].K_O: expected 2 values (one per joint) or one scalar, got 3");
  EXPECT_EQ(ParseError("momentum", {{"velocity_cutoff_hz", -5}}, 2),
            "file.json: observers[0].velocity_cutoff_hz: expected a number > 0, got -5");
  EXPECT_EQ(ParseError("momentum", {{"use_tau_cmd", 1}}, 2),
            "file.json: observers[0].use_tau_cmd: expected true or false, got 1");
}

// The momentum observer refuses K_O Ts >= 1 (K_O = 1000 at Ts = 1 ms) as bad input, and
// accepts K_O = 999.
TEST(ObserverParams, MomentumNeedsKoDtBelowOne) {
  Pendulum p;
  EXPECT_THROW(MakeObserver("momentum", p.Xml(), p.Friction(), {{"K_O", 1000}}), InputError);
  EXPECT_NO_THROW(MakeObserver("momentum", p.Xml(), p.Friction(), {{"K_O", 999}}));
}

// ---------------------------------------------------------------- linear observer stability

// Explicit Euler of the linear error dynamics e' = A e is e_{k+1} = (I + Ts A) e_k: stable at
// the paper's gains, every |1 + Ts s_i| < 1 for the roots s_i of s^3 + k1 s^2 + k2 s + k3, at
// the values quoted in observers/third_order_observer.h.
TEST(LinearObserver, EulerStableAtPapersGains) {
  const double k1 = 400, k2 = 120000, k3 = 8000000;
  Eigen::Matrix3d A;
  A << -k1, 1, 0, -k2, 0, 1, -k3, 0, 0;
  Eigen::EigenSolver<Eigen::Matrix3d> es(A);
  std::vector<double> re, mag;
  for (int i = 0; i < 3; ++i) {
    const std::complex<double> s = es.eigenvalues()[i];
    EXPECT_LT(s.real(), 0);
    re.push_back(s.real());
    mag.push_back(std::abs(1.0 + kTs * s));
    EXPECT_LT(mag.back(), 1.0);
  }
  std::sort(re.begin(), re.end());
  std::sort(mag.begin(), mag.end());
  EXPECT_NEAR(re[0], -156.98, 0.01);  // complex pair -156.98 +- 261.43j
  EXPECT_NEAR(re[2], -86.03, 0.01);
  EXPECT_NEAR(mag[0], 0.8826, 1e-4);
  EXPECT_NEAR(mag[2], 0.9140, 1e-4);
}

// ---------------------------------------------------------------- single steps by hand

// Hand reference of eq. (5) / eq. (40) with explicit Euler for the pendulum.
struct ThirdOrderRef {
  bool super_twisting;
  double k1, k2, k3, N;
  Pendulum p;
  double th1, th2 = 0, th3 = 0;
  void Step(double q) {
    const double e = q - th1;
    const double g = p.Accel(RefSat(th1, N), RefSat(th2, N));
    const double f1 = super_twisting ? RefSig23(e) : e;
    const double f2 = super_twisting ? RefSig13(e) : e;
    const double f3 = super_twisting ? RefSgn(e) : e;
    const double n1 = th1 + kTs * (th2 + k1 * f1);
    const double n2 = th2 + kTs * (th3 + g + k2 * f2);
    const double n3 = th3 + kTs * k3 * f3;
    th1 = n1, th2 = n2, th3 = n3;
  }
  double TauHat() const { return p.M() * th3; }
};

// Measurements chosen to exercise: positive / negative e1, a large e1 that drives th2~ past N
// (so sat_N(th2~) clips in the next step), q0 > N (sat_N(th1~) clips from the start), and an
// exactly zero e1 (sig(0) = sgn(0) = 0; the measurement is set equal to the reference th1~).
void RunThirdOrderAgainstHand(const std::string& kind, bool st, double k1, double k2, double k3) {
  Pendulum p;
  const double N = 0.5, q0 = 0.7;
  auto obs =
      MakeObserver(kind, p.Xml(), p.Friction(), {{"k1", k1}, {"k2", k2}, {"k3", k3}, {"N", N}});
  ThirdOrderRef ref{st, k1, k2, k3, N, p, q0};
  Eigen::VectorXd q(1);
  q[0] = q0;
  obs->Reset(q);
  EXPECT_EQ(obs->TauHat()[0], 0.0);
  EXPECT_EQ(obs->QdHat()[0], 0.0);
  const double kSameAsEstimate = std::numeric_limits<double>::infinity();
  const std::vector<double> meas = {0.7 + 3e-4,      0.7 - 2e-4, 1.7,  1.7,
                                    kSameAsEstimate, 0.65,       -0.2, 0.1};
  bool th2_clipped = false;
  for (size_t k = 0; k < meas.size(); ++k) {
    q[0] = std::isinf(meas[k]) ? ref.th1 : meas[k];
    ObserverInput in;
    in.t = (k + 1) * kTs;
    in.q_meas = &q;
    obs->Update(in);
    th2_clipped |= std::fabs(ref.th2) > N;
    ref.Step(q[0]);
    ExpectRel(obs->TauHat()[0], ref.TauHat(), "tau_hat", k);
    ExpectRel(obs->QdHat()[0], ref.th2, "qd_hat", k);
  }
  EXPECT_TRUE(th2_clipped) << "the sequence should drive |th2~| past N";
}

// Eight STSMO steps on the pendulum equal the hand explicit-Euler steps of eq. (5) to 1e-12
// relative, through sign changes, a zero error and sat_N clipping.
TEST(StsmoObserver, StepsMatchHandComputedEq5) {
  RunThirdOrderAgainstHand("stsmo", true, 50, 700, 1800);
}

// Eight linear-observer steps on the pendulum equal the hand explicit-Euler steps of eq. (40)
// to 1e-12 relative, through sign changes, a zero error and sat_N clipping.
TEST(LinearObserver, StepsMatchHandComputedEq40) {
  RunThirdOrderAgainstHand("linear", false, 400, 120000, 8000000);
}

// One step of eq. (5) from the initial state, fully written out: th1~ = q0, th2~ = th3~ = 0.
TEST(StsmoObserver, FirstStepWrittenOut) {
  Pendulum p;
  auto obs = MakeObserver("stsmo", p.Xml(), p.Friction(), nlohmann::json::object());
  Eigen::VectorXd q(1);
  q[0] = 0.2;
  obs->Reset(q);
  q[0] = 0.2 - 8e-6;  // e1 = -8e-6: sig^{1/3} = -0.02, sgn = -1
  ObserverInput in;
  in.q_meas = &q;
  obs->Update(in);
  const double g0 = -(p.m * kGravity * p.l * std::sin(0.2) + p.fb) / p.M();  // qd~ = 0: no f_c
  EXPECT_NEAR(obs->QdHat()[0], kTs * (g0 + 700 * -0.02), 1e-12);
  EXPECT_NEAR(obs->TauHat()[0], p.M() * kTs * 1800 * -1.0, 1e-12);
}

// Hand reference of the momentum observer for the pendulum (M constant, so M_dot = 0; C = 0).
TEST(MomentumObserver, StepsMatchHandComputed) {
  Pendulum p;
  for (bool use_cmd : {false, true}) {
    SCOPED_TRACE(use_cmd ? "use_tau_cmd" : "angles only");
    const double ko = 80, fc_hz = 30;
    auto obs = MakeObserver("momentum", p.Xml(), p.Friction(),
                            {{"K_O", ko}, {"velocity_cutoff_hz", fc_hz}, {"use_tau_cmd", use_cmd}});
    const double w = 2 * M_PI * fc_hz, beta = kTs * w / (1 + kTs * w);
    double q_prev = 0.4, v = 0, integral = 0, r = 0;
    const double p0 = 0;
    Eigen::VectorXd q(1), tau_cmd(1);
    q[0] = q_prev;
    obs->Reset(q);
    const std::vector<double> meas = {0.4, 0.401, 0.403, 0.4025, 0.399, 0.399};
    const std::vector<double> cmds = {1.0, -0.5, 2.0, 0.0, 0.3, 0.3};
    for (size_t k = 0; k < meas.size(); ++k) {
      q[0] = meas[k];
      tau_cmd[0] = cmds[k];
      ObserverInput in;
      in.q_meas = &q;
      in.tau_applied = &tau_cmd;
      obs->Update(in);
      v += beta * ((meas[k] - q_prev) / kTs - v);
      q_prev = meas[k];
      const double sg = (v > 0) - (v < 0);
      const double G = p.m * kGravity * p.l * std::sin(meas[k]);
      const double f = p.fc * sg + (p.fv + p.damping) * v + p.fb;
      integral += kTs * ((use_cmd ? cmds[k] : 0.0) - G - f + r);
      r = ko * (p.M() * v - p0 - integral);
      ExpectRel(obs->TauHat()[0], use_cmd ? cmds[k] + r : r, "tau_hat", k);
      ExpectRel(obs->QdHat()[0], v, "qd_hat", k);
    }
  }
}

// ---------------------------------------------------------------- 2-DOF coupled checks

// Reference pieces from the nominal model's separate queries (MassMatrix, Bias, Friction) and
// an Eigen solve, instead of the one-pass FreeAcceleration the observers use.
struct DoubleRef {
  std::unique_ptr<NominalDynamics> nom = MakeNominal(kDoubleXml, DoubleFriction());
  Eigen::MatrixXd M(const Eigen::VectorXd& q) {
    Eigen::MatrixXd m(2, 2);
    nom->MassMatrix(q, m);
    return m;
  }
  Eigen::VectorXd Accel(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    Eigen::VectorXd b(2), f(2);
    nom->Bias(q, qd, b);
    nom->Friction(qd, f);
    return -M(q).llt().solve(b + f);
  }
};

void ExpectVecRel(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const char* what, int k) {
  for (int i = 0; i < a.size(); ++i)
    EXPECT_NEAR(a[i], b[i], 1e-10 * std::max(1.0, b.cwiseAbs().maxCoeff()))
        << what << "[" << i << "] at step " << k;
}

// STSMO and linear observer on the double pendulum with per-joint gains: six steps equal a
// reference built from the separate MassMatrix, Bias and Friction queries, to 1e-10 relative.
TEST(ThirdOrderObservers, TwoDofStepsMatchCoupledReference) {
  for (bool st : {true, false}) {
    SCOPED_TRACE(st ? "stsmo" : "linear");
    const Eigen::Vector3d k =
        st ? Eigen::Vector3d(50, 700, 1800) : Eigen::Vector3d(400, 1.2e5, 8e6);
    const double N = 0.8;
    auto obs = MakeObserver(st ? "stsmo" : "linear", kDoubleXml, DoubleFriction(),
                            {{"k1", {k[0], 1.5 * k[0]}},
                             {"k2", {k[1], 0.5 * k[1]}},
                             {"k3", {k[2], 2 * k[2]}},
                             {"N", N}});
    DoubleRef ref;
    Eigen::VectorXd th1(2), th2 = Eigen::VectorXd::Zero(2), th3 = Eigen::VectorXd::Zero(2);
    th1 << 0.3, -1.1;  // joint 2 starts outside N: sat_N clips M and g
    obs->Reset(th1);
    const Eigen::Vector2d gain_scale1(1, 1.5), gain_scale2(1, 0.5), gain_scale3(1, 2);
    std::vector<Eigen::Vector2d> meas = {{0.3005, -1.1002}, {0.2999, -1.0995}, {0.31, -1.05},
                                         {0.32, -0.9},      {0.33, -0.85},     {0.335, -0.84}};
    for (size_t s = 0; s < meas.size(); ++s) {
      Eigen::VectorXd q = meas[s];
      ObserverInput in;
      in.q_meas = &q;
      obs->Update(in);
      Eigen::VectorXd s1 = th1.unaryExpr([&](double x) { return RefSat(x, N); });
      Eigen::VectorXd s2 = th2.unaryExpr([&](double x) { return RefSat(x, N); });
      const Eigen::VectorXd g = ref.Accel(s1, s2);
      const Eigen::MatrixXd M = ref.M(s1);
      Eigen::VectorXd n1(2), n2(2), n3(2);
      for (int i = 0; i < 2; ++i) {
        const double e = q[i] - th1[i];
        const double f1 = st ? RefSig23(e) : e, f2 = st ? RefSig13(e) : e, f3 = st ? RefSgn(e) : e;
        n1[i] = th1[i] + kTs * (th2[i] + k[0] * gain_scale1[i] * f1);
        n2[i] = th2[i] + kTs * (th3[i] + g[i] + k[1] * gain_scale2[i] * f2);
        n3[i] = th3[i] + kTs * k[2] * gain_scale3[i] * f3;
      }
      th1 = n1, th2 = n2, th3 = n3;
      ExpectVecRel(obs->TauHat(), M * th3, "tau_hat", s);
      ExpectVecRel(obs->QdHat(), th2, "qd_hat", s);
    }
  }
}

// The momentum observer on the double pendulum, with and without the commanded torque: five
// steps equal a reference with M_dot from a one-sample difference of M, to 1e-10 relative.
TEST(MomentumObserver, TwoDofStepsMatchCoupledReference) {
  for (bool use_cmd : {false, true}) {
    SCOPED_TRACE(use_cmd ? "use_tau_cmd" : "angles only");
    const double fc_hz = 40;
    const Eigen::Vector2d ko(60, 120);
    auto obs = MakeObserver(
        "momentum", kDoubleXml, DoubleFriction(),
        {{"K_O", {ko[0], ko[1]}}, {"velocity_cutoff_hz", fc_hz}, {"use_tau_cmd", use_cmd}});
    DoubleRef ref;
    const double w = 2 * M_PI * fc_hz, beta = kTs * w / (1 + kTs * w);
    Eigen::VectorXd q_prev(2), v = Eigen::VectorXd::Zero(2), integral = Eigen::VectorXd::Zero(2),
                               r = Eigen::VectorXd::Zero(2);
    q_prev << 0.2, 0.9;
    obs->Reset(q_prev);
    Eigen::MatrixXd M_prev = ref.M(q_prev);
    const Eigen::VectorXd p0 = M_prev * v;
    std::vector<Eigen::Vector2d> meas = {
        {0.201, 0.898}, {0.203, 0.894}, {0.206, 0.888}, {0.21, 0.88}, {0.212, 0.875}};
    for (size_t s = 0; s < meas.size(); ++s) {
      Eigen::VectorXd q = meas[s], tau_cmd(2);
      tau_cmd << 1.0 + s, -0.5 * s;
      ObserverInput in;
      in.q_meas = &q;
      in.tau_applied = &tau_cmd;
      obs->Update(in);
      v += beta * ((q - q_prev) / kTs - v);
      q_prev = q;
      const Eigen::MatrixXd M = ref.M(q);
      Eigen::VectorXd bias(2), f(2);
      ref.nom->Bias(q, v, bias);  // C(q, v) v + G(q)
      ref.nom->Friction(v, f);
      // C^T v - G = M_dot v - (C v + G), M_dot from the one-sample difference of M.
      const Eigen::VectorXd beta_known = (M - M_prev) * v / kTs - bias - f;
      const Eigen::VectorXd tau_known = use_cmd ? tau_cmd : Eigen::VectorXd::Zero(2).eval();
      integral += kTs * (beta_known + r + tau_known);
      r = ko.cwiseProduct(M * v - p0 - integral);
      M_prev = M;
      ExpectVecRel(obs->TauHat(), use_cmd ? Eigen::VectorXd(tau_cmd + r) : r, "tau_hat", s);
      ExpectVecRel(obs->QdHat(), v, "qd_hat", s);
    }
  }
}

// ---------------------------------------------------------------- real-time safety

// Every registered observer, in each of its modes, allocates nothing in 200 Update calls after
// a warm-up (the counter does see an Eigen allocation).
TEST(Observers, UpdateDoesNotAllocate) {
  for (const ObserverInfo& info : ObserverRegistry()) {
    for (const nlohmann::json& params : armbench::testing::ModeVariants(info.params())) {
      SCOPED_TRACE(armbench::testing::CaseName(info.name, params));
      auto obs = MakeObserver(info.name, kDoubleXml, DoubleFriction(), params);
      Eigen::VectorXd q(2), tau_cmd(2);
      q << 0.1, 0.2;
      tau_cmd << 0.5, -0.3;
      obs->Reset(q);
      ObserverInput in;
      in.q_meas = &q;
      in.tau_applied = &tau_cmd;
      obs->Update(in);  // warm-up outside the counted region
      g_mallocs = 0;
      g_count_mallocs = true;
      for (int k = 0; k < 200; ++k) {
        q[0] = 0.1 + 1e-3 * std::sin(0.05 * k);
        q[1] = 0.2 - 2e-3 * std::cos(0.03 * k);
        in.t = k * kTs;
        obs->Update(in);
      }
      g_count_mallocs = false;
      EXPECT_EQ(g_mallocs.load(), 0);
      // Positive control: the counter does see an Eigen allocation.
      g_count_mallocs = true;
      Eigen::VectorXd probe = Eigen::VectorXd::Ones(64);
      g_count_mallocs = false;
      EXPECT_GT(g_mallocs.load(), 0);
      EXPECT_EQ(probe.sum(), 64.0);
      EXPECT_TRUE(obs->TauHat().allFinite());
    }
  }
}

}  // namespace
}  // namespace armbench::test_observers
