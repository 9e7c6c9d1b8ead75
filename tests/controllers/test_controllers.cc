// SPDX-License-Identifier: MIT
// The five position controllers of the controller paper (Wang, Ji, Zhai 2023) and their shared
// law: Sig/Sat hand values, each law's torque and filter step against numbers computed by
// hand, term by term, from eq. (16)-(18) and (38)-(44) (outside this code base), parameter
// validation and the registry.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "controllers/output_feedback_pd.h"
#include "controllers/registry.h"
#include "core/error.h"
#include "model/arm_model.h"
#include "model/nominal_dynamics.h"

namespace armbench::test_controllers {
namespace {

using nlohmann::json;

// 3-DOF arm of the paper's kind: vertical joint 1, two pitch joints, joint damping D.
std::string Arm3Xml(const char* gravity) {
  return std::string(
             R"(<mujoco model="arm3_test"><option timestep="0.001" integrator="Euler" gravity=")") +
         gravity + R"("/>
  <worldbody>
    <body name="l1"><joint name="j1" axis="0 0 1" damping="0.193"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.2" size="0.04" mass="1"/>
      <body name="l2" pos="0 0 0.2"><joint name="j2" axis="0 1 0" damping="0.852"/>
        <geom type="capsule" fromto="0 0 0 0.2 0 0" size="0.03" mass="0.5"/>
        <body name="l3" pos="0.2 0 0"><joint name="j3" axis="0 1 0" damping="1.524"/>
          <geom type="capsule" fromto="0 0 0 0.25 0 0" size="0.025" mass="0.8"/>
        </body></body></body>
  </worldbody>
  <actuator><motor joint="j1"/><motor joint="j2"/><motor joint="j3"/></actuator></mujoco>)";
}

const char kArm1Xml[] = R"(<mujoco><option gravity="0 0 0"/><worldbody>
  <body><joint name="j1" axis="0 0 1"/><geom type="sphere" size="0.1" pos="0.2 0 0"/></body>
  </worldbody><actuator><motor joint="j1"/></actuator></mujoco>)";

PluginSetup MakeSetup(const std::string& xml) {
  MjModelPtr m = LoadMjcfString(xml);
  PluginSetup s;
  s.n = m->nv;
  s.dt = 1e-3;
  s.layout = ResolveArm(m.get(), "test");
  s.nominal = std::make_unique<NominalDynamics>(std::move(m), FrictionParams::Zero(s.n));
  return s;
}

ParamValues Parse(const std::string& kind, const json& params, int n) {
  const ControllerInfo* info = FindController(kind);
  EXPECT_NE(info, nullptr) << kind;
  return ParseParams(info->params(), params, n, "test.json", "controller");
}

std::unique_ptr<Controller> Build(const std::string& kind, const json& params = json::object(),
                                  const std::string& xml = Arm3Xml("0 0 0")) {
  PluginSetup s = MakeSetup(xml);
  const int n = s.n;
  return FindController(kind)->make(std::move(s), Parse(kind, params, n));
}

OutputFeedbackPd& AsOfpd(Controller& c) {
  auto* p = dynamic_cast<OutputFeedbackPd*>(&c);
  EXPECT_NE(p, nullptr);
  return *p;
}

Eigen::VectorXd Vec3(double a, double b, double c) { return Eigen::Vector3d(a, b, c); }

void ExpectNear(const Eigen::VectorXd& got, const Eigen::VectorXd& want, double tol,
                const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (Eigen::Index i = 0; i < got.size(); ++i)
    EXPECT_NEAR(got[i], want[i], tol) << what << " [" << i << "]";
}

// ---- each law at a hand-computed state ------------------------------------------------------
// Paper gains (section 4): kp [10 6 6], kd [14 6 6], ke 8, A 100, B 20, lambda 0.2, a1 0.5,
// a2 0.75; dt 1 ms; zero gravity so g(q) = 0. q_d = [1.5, -0.2, 0.1]; tick 0 at
// q0 = [0.01, 0.02, -0.06] (so e0 = [-1.49, 0.22, -0.16], v0 = B q0 = [0.2, 0.4, -1.2]: joint 1
// error and joint 3 estimate are saturated), tick 1 at q1 = [0.012, 0.018, -0.058].
// Example, LOPD+S joint 1 at tick 0: eps0 = (I + 0.2 T) e0 = [-2.098, 0.638, 0.03], so
// tau_1 = -10(-1.49) - 14(0.2) - 8 (1.4(-2.098) - 0.2(0.638) - 0.2(0.03)) = 36.6664.
struct HandCase {
  const char* kind;
  json params;
  Eigen::Vector3d tau0, tau1, qc2;  // torque at ticks 0 and 1, q_c after both ticks
};

class ControllerHandValues : public ::testing::TestWithParam<HandCase> {};

// Each law's torque at ticks 0 and 1 equals the hand-computed value to 1e-12, v at tick 0 is
// B q0 and q_c after both ticks equals the hand value to 1e-15 (state and gains above).
TEST_P(ControllerHandValues, TorqueAndFilterStep) {
  const HandCase& c = GetParam();
  auto ctrl = Build(c.kind, c.params);
  const Eigen::VectorXd q_d = Vec3(1.5, -0.2, 0.1);
  const Eigen::VectorXd q0 = Vec3(0.01, 0.02, -0.06), q1 = Vec3(0.012, 0.018, -0.058);
  Eigen::VectorXd tau(3);
  ctrl->Reset(q0);
  ControlInput in;  // qd_ref / qdd_ref left null: a regulator must not read them
  in.q_ref = &q_d;
  in.q_meas = &q0;
  ctrl->Update(in, tau);
  ExpectNear(tau, c.tau0, 1e-12, std::string(c.kind) + " tau tick 0");
  // After one step q_c = -dt A Phi(B q0).
  ExpectNear(AsOfpd(*ctrl).Signal(0), 20.0 * q0, 1e-15, "v tick 0 = B q0");
  in.t = 1e-3;
  in.q_meas = &q1;
  ctrl->Update(in, tau);
  ExpectNear(tau, c.tau1, 1e-12, std::string(c.kind) + " tau tick 1");
  ExpectNear(AsOfpd(*ctrl).FilterState(), c.qc2, 1e-15, std::string(c.kind) + " q_c after 2");
}

INSTANTIATE_TEST_SUITE_P(
    FiveLaws, ControllerHandValues,
    ::testing::Values(
        HandCase{"sofpd_s",
                 json::object(),
                 {16.4941362272654, -16.8778435642618, 6.13810153057667},
                 {16.3471332341132, -16.3714258888312, 6.03093425489079},
                 {-0.0609389011788059, -0.0918126872753812, 0.218035226990507}},
        // Remark 2 filter: Sat^a2 clips the joint 3 step at |v| >= 1 (q_c3 = 0.1 + 0.1).
        HandCase{"sofpd_s",
                 json{{"filter", "sat"}},
                 {16.4941362272654, -16.8778435642618, 6.13810153057667},
                 {16.3471332341132, -16.3714258888312, 6.03093425489079},
                 {-0.0609389011788059, -0.0918126872753812, 0.2}},
        HandCase{"sofpd",
                 json::object(),
                 {3.73900966300059, -6.60898264809611, 8.4},
                 {3.58297321358148, -6.14048434047215, 8.38495282972221},
                 {-0.0609389011788059, -0.0918126872753812, 0.218035226990507}},
        HandCase{"lopd_s",
                 json::object(),
                 {36.6664, -14.1744, 5.488},
                 {36.33376, -13.63312, 4.48336},
                 {-0.042, -0.072, 0.224}},
        HandCase{"sopd",
                 json::object(),
                 {6.26999294245324, -3.57880214248952, 5.95381866785792},
                 {5.994805731431, -3.15557891084655, 5.69187574090834},
                 {-0.0414143530956544, -0.0691267782379195, 0.162560233705374}},
        HandCase{"sopd_s",
                 json::object(),
                 {18.0873914869842, -11.3949588189856, 4.96704098863803},
                 {17.814405231171, -10.92855477611, 4.58573481439279},
                 {-0.042, -0.072, 0.224}}),
    [](const ::testing::TestParamInfo<HandCase>& info) {
      return std::string(info.param.kind) + (info.param.params.empty() ? "" : "_filter_sat");
    });

// ---- the filter integrates eq. (18) / (38) / (41) / (43) by explicit Euler -----------------

double HandPhi(const std::string& shape, double x) {
  if (shape == "sig") return std::pow(std::fabs(x), 0.75) * (x > 0 ? 1 : -1);
  if (shape == "sat")
    return std::fabs(x) >= 1 ? (x > 0 ? 1 : -1) : std::pow(std::fabs(x), 0.75) * (x > 0 ? 1 : -1);
  if (shape == "tanh") return std::tanh(x);
  return x;
}

struct FilterCase {
  const char* kind;
  json params;
  const char* shape;
};

class FilterRecursion : public ::testing::TestWithParam<FilterCase> {};

// Over 300 ticks along a known path, each law's filter signal v and state q_c equal a hand
// explicit-Euler step q_c += -dt A Phi(q_c + B q) with its own Phi, to 1e-12.
TEST_P(FilterRecursion, MatchesHandEulerOverManyTicks) {
  const FilterCase& c = GetParam();
  auto ctrl = Build(c.kind, c.params);
  // q moves along a known path; q_c,k+1 = q_c,k - dt A Phi(q_c,k + B q_k), q_c,0 = 0.
  const Eigen::VectorXd q_d = Vec3(0.4, 0.4, 0.4);
  Eigen::VectorXd q = Vec3(0.3, -0.02, 0.001), tau(3);
  ctrl->Reset(q);
  ControlInput in;
  in.q_ref = &q_d;
  in.q_meas = &q;
  double qc[3] = {0, 0, 0};
  for (int k = 0; k < 300; ++k) {
    for (int i = 0; i < 3; ++i) q[i] = (0.3 - 0.1 * i) * std::cos(0.01 * k + i);
    ctrl->Update(in, tau);
    for (int i = 0; i < 3; ++i) {
      const double v = qc[i] + 20.0 * q[i];
      EXPECT_NEAR(AsOfpd(*ctrl).Signal(0)[i], v, 1e-12) << "v at tick " << k;
      qc[i] -= 1e-3 * 100.0 * HandPhi(c.shape, v);
    }
  }
  ExpectNear(AsOfpd(*ctrl).FilterState(), Vec3(qc[0], qc[1], qc[2]), 1e-12, c.shape);
}

INSTANTIATE_TEST_SUITE_P(Filters, FilterRecursion,
                         ::testing::Values(FilterCase{"sofpd_s", json::object(), "sig"},
                                           FilterCase{"sofpd", json{{"filter", "sat"}}, "sat"},
                                           FilterCase{"lopd_s", json::object(), "identity"},
                                           FilterCase{"sopd", json::object(), "tanh"},
                                           FilterCase{"sopd_s", json::object(), "identity"}),
                         [](const ::testing::TestParamInfo<FilterCase>& info) {
                           return std::string(info.param.kind) + "_" + info.param.shape;
                         });

// A given a2 replaces the derived filter exponent (a2 = 1: q_c after one tick is -dt A B q0
// exactly); without it a2 = (a1 + 1) / 2 (0.75 by default, 0.6 for a1 = 0.2).
TEST(OutputFeedbackPd, GivenA2ReplacesDerived) {
  // a2 = 1 makes Sig^a2 linear: q_c after one tick = -dt A B q0 exactly.
  auto ctrl = Build("sofpd_s", json{{"a2", 1.0}});
  const Eigen::VectorXd q_d = Vec3(0, 0, 0), q0 = Vec3(0.01, -0.02, 0.2);
  Eigen::VectorXd tau(3);
  ctrl->Reset(q0);
  ControlInput in;
  in.q_ref = &q_d;
  in.q_meas = &q0;
  ctrl->Update(in, tau);
  ExpectNear(AsOfpd(*ctrl).FilterState(), -0.1 * 20.0 * q0, 1e-15, "q_c with a2 = 1");
  EXPECT_DOUBLE_EQ(AsOfpd(*Build("sofpd_s")).law().filter.a, 0.75);  // (a1 + 1) / 2
  EXPECT_DOUBLE_EQ(AsOfpd(*Build("sofpd", json{{"a1", 0.2}})).law().filter.a, 0.6);
}

// For every registered law of this family, the torque with gravity minus the torque without is
// the nominal g(q) at the measured angle, to 1e-12.
TEST(OutputFeedbackPd, GravityAtMeasuredAngle) {
  const Eigen::VectorXd q_d = Vec3(0.5, 0.5, 0.5), q = Vec3(0.1, 0.7, -0.4);
  Eigen::VectorXd tau_g(3), tau_0(3), g(3);
  int laws = 0;
  for (const ControllerInfo& info : ControllerRegistry()) {
    const std::string kind = info.name;
    auto with_g = Build(kind, json::object(), Arm3Xml("0 0 -9.81"));
    if (!dynamic_cast<OutputFeedbackPd*>(with_g.get())) continue;  // another family
    ++laws;
    auto without = Build(kind, json::object(), Arm3Xml("0 0 0"));
    ControlInput in;
    in.q_ref = &q_d;
    in.q_meas = &q;
    with_g->Reset(q);
    without->Reset(q);
    with_g->Update(in, tau_g);
    without->Update(in, tau_0);
    NominalDynamics nd(LoadMjcfString(Arm3Xml("0 0 -9.81")), FrictionParams::Zero(3));
    nd.Gravity(q, g);
    EXPECT_GT(g.norm(), 1.0);  // the test would be empty otherwise
    ExpectNear(tau_g - tau_0, g, 1e-12, std::string(kind) + " g(q)");
  }
  EXPECT_GE(laws, 1);  // the family is registered
}

// The laws name their signals (v, eps, E with synchronization; v, E without), eps and E at
// tick 0 are the hand values (1e-14), and Reset zeroes q_c so the next tick repeats the first.
TEST(OutputFeedbackPd, SignalsAndReset) {
  auto sync = Build("sofpd_s");
  auto plain = Build("sofpd");
  EXPECT_EQ(sync->SignalNames(), (std::vector<std::string>{"v", "eps", "E"}));
  EXPECT_EQ(plain->SignalNames(), (std::vector<std::string>{"v", "E"}));
  const Eigen::VectorXd q_d = Vec3(1.5, -0.2, 0.1), q0 = Vec3(0.01, 0.02, -0.06);
  Eigen::VectorXd tau(3), tau_first(3);
  ControlInput in;
  in.q_ref = &q_d;
  in.q_meas = &q0;
  sync->Reset(q0);
  sync->Update(in, tau_first);
  // e0 = [-1.49, 0.22, -0.16]: E = T e0 = [-3.04, 2.09, 0.95], eps = e0 + 0.2 E.
  ExpectNear(sync->Signal(1), Vec3(-2.098, 0.638, 0.03), 1e-14, "eps");
  ExpectNear(sync->Signal(2), Vec3(-3.04, 2.09, 0.95), 1e-14, "E");
  for (int k = 0; k < 10; ++k) sync->Update(in, tau);
  EXPECT_GT(AsOfpd(*sync).FilterState().norm(), 0.1);
  sync->Reset(q0);  // zero controller state again
  EXPECT_EQ(AsOfpd(*sync).FilterState().norm(), 0.0);
  sync->Update(in, tau);
  ExpectNear(tau, tau_first, 0.0, "first tick after Reset");
}

// The synchronized laws (SOFPD+S, SOPD+S) refuse a one-joint arm as bad input; SOFPD+ runs on
// it with the signal v alone.
TEST(OutputFeedbackPd, SynchronizationNeedsTwoJoints) {
  EXPECT_THROW(Build("sofpd_s", json{{"kp", 1}, {"kd", 1}}, kArm1Xml), InputError);
  EXPECT_THROW(Build("sopd_s", json{{"kp", 1}, {"kd", 1}}, kArm1Xml), InputError);
  auto one = Build("sofpd", json{{"kp", 1}, {"kd", 1}}, kArm1Xml);  // no T needed
  EXPECT_EQ(one->SignalNames(), (std::vector<std::string>{"v"}));
}

// ---- parameter validation ---------------------------------------------------------------------

std::string ParseError(const std::string& kind, const json& params, int n) {
  try {
    Parse(kind, params, n);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// a1 of 0, 1, -0.5 or 1.5 is refused naming controller.a1 and the open interval (0, 1); 0.9 is
// accepted; a2 = 0 is refused naming controller.a2.
TEST(ControllerParams, ExponentOutsideUnitInterval) {
  for (double a1 : {0.0, 1.0, -0.5, 1.5}) {
    const std::string err = ParseError("sofpd_s", json{{"a1", a1}}, 3);
    EXPECT_NE(err.find("controller.a1: expected a number in (0, 1)"), std::string::npos) << err;
  }
  EXPECT_EQ(ParseError("sofpd", json{{"a1", 0.9}}, 3), "");
  EXPECT_NE(ParseError("sofpd_s", json{{"a2", 0.0}}, 3).find("controller.a2"), std::string::npos);
}

// A 2-vector kp on a 3-joint arm is refused, and so are the paper's 3-vector default kp/kd on
// a 6-joint arm; scalar ke, A, B broadcast, so a 6-joint user gives kp and kd alone.
TEST(ControllerParams, WrongLengthGainsAreRejected) {
  const std::string err = ParseError("sofpd_s", json{{"kp", {1, 2}}}, 3);
  EXPECT_NE(err.find("controller.kp: expected 3 values"), std::string::npos) << err;
  // The paper's 3-vector defaults of kp/kd do not fit a 6-DOF arm: the user is told.
  const std::string err6 = ParseError("sopd", json::object(), 6);
  EXPECT_NE(err6.find("controller.kp: expected 6 values"), std::string::npos) << err6;
  // Scalar defaults (ke, A, B) broadcast, so kp and kd are all a 6-DOF user must give.
  EXPECT_EQ(ParseError("sofpd_s", json{{"kp", 5}, {"kd", {1, 2, 3, 4, 5, 6}}}, 6), "");
}

// An unknown filter choice, a negative ke and a field the law does not have are refused; the
// defaults resolve to the paper's gains (kp [10 6 6], ke 8, filter sig), a2 left derived.
TEST(ControllerParams, ChoicesSignsAndUnknownKeys) {
  EXPECT_NE(ParseError("sofpd_s", json{{"filter", "tanh"}}, 3).find("expected one of: sig, sat"),
            std::string::npos);
  EXPECT_NE(ParseError("lopd_s", json{{"ke", -1}}, 3).find("controller.ke"), std::string::npos);
  EXPECT_NE(ParseError("sopd", json{{"lambda", 0.2}}, 3).find("unknown field"), std::string::npos);
  EXPECT_NE(ParseError("sofpd", json{{"ke", 8}}, 3).find("unknown field"), std::string::npos);
  const ParamValues p = Parse("sofpd_s", json::object(), 3);
  EXPECT_FALSE(p.Has("a2"));  // derived, not resolved to a number
  EXPECT_EQ(p.Resolved().at("kp"), json({10.0, 6.0, 6.0}));
  EXPECT_EQ(p.Resolved().at("ke"), json({8.0, 8.0, 8.0}));
  EXPECT_EQ(p.Resolved().at("filter"), "sig");
}

// The registry is sorted by name, each entry is found by its name and listed in
// ControllerNames(), and an unknown or empty name finds nothing.
TEST(ControllerRegistry, SortedAndFindable) {
  const auto& table = ControllerRegistry();
  for (size_t i = 1; i < table.size(); ++i)
    EXPECT_LT(std::string(table[i - 1].name), std::string(table[i].name));
  for (const ControllerInfo& entry : table) {
    EXPECT_EQ(FindController(entry.name), &entry) << entry.name;
    EXPECT_NE(ControllerNames().find(entry.name), std::string::npos) << entry.name;
  }
  EXPECT_EQ(FindController("sofpd_s2"), nullptr);
  EXPECT_EQ(FindController(""), nullptr);
}

}  // namespace
}  // namespace armbench::test_controllers
