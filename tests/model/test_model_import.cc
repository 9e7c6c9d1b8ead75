// SPDX-License-Identifier: MIT
// armbench model import / model check on synthetic models in the Menagerie patterns
// (tests/models/: position servos through gainprm/biasprm and <position> with kv/dampratio/
// inheritrange, default classes, a slide-joint gripper with an equality constraint and a tendon,
// keyframes, implicitfast, autolimits, actuatorfrcrange, gravcomp, camera resolution, meshes in
// a meshdir): each imports, passes model check, and runs both studies for 2 s; each structure
// armbench cannot drive is refused with one line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_support.h"
#include "model/arm_model.h"

namespace armbench::test_model_import {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;
using testing::ScratchDir;

std::string TestModel(const std::string& name) {
  return std::string(ARMBENCH_SOURCE_DIR) + "/tests/models/" + name;
}

std::string Quote(const std::string& s) { return "'" + s + "'"; }

// Imports `model` into dir/imported.xml; the result of the command.
testing::CliResult Import(const std::string& model, const ScratchDir& dir,
                          const std::string& extra = "") {
  return testing::RunArmbench("model import " + Quote(TestModel(model)) + " -o " +
                              Quote(dir / "imported.xml") + " " + extra);
}

json Rows(int n, const json& row) { return json(std::vector<json>(n, row)); }

// The observer study (Table 2 pair plus the momentum observer) on an n-joint arm, 2 s.
json ObserverScenario(const std::string& model, int n) {
  return {{"model", model},
          {"duration", 2.0},
          {"initial", {{"on_reference", true}}},
          // Around -0.5 rad: inside every joint range of the synthetic arms (the gripper arm's
          // wrist joint ranges over [-3, 0], so a reference around 0 would leave it).
          {"reference",
           {{"kind", "sinusoid"},
            {"offset", std::vector<double>(n, -0.5)},
            {"amplitude", Rows(n, {0.2, 0.1})},
            {"frequency_hz", Rows(n, {0.2, 0.4})},
            {"phase", Rows(n, {0.0, 1.0})}}},
          {"controller", {{"kind", "pd_gravity"}, {"kp", 200}, {"kd", 20}}},
          {"observers",
           {{{"kind", "linear"}, {"id", "linear"}},
            {{"kind", "stsmo"}, {"id", "stsmo"}},
            {{"kind", "momentum"}, {"id", "momentum"}}}},
          {"report", "observer_table2"}};
}

// The controller study (SOFPD+S to a setpoint) on an n-joint arm, 2 s.
json ControllerScenario(const std::string& model, int n) {
  return {{"model", model},
          {"duration", 2.0},
          {"initial", {{"q", std::vector<double>(n, 0.0)}, {"qd", std::vector<double>(n, 0.0)}}},
          {"reference", {{"kind", "setpoint"}, {"q", std::vector<double>(n, -0.3)}}},
          {"controller", {{"kind", "sofpd_s"}, {"kp", 10}, {"kd", 10}}},
          {"report", "controller_study"},
          {"variants",
           {{{"name", "sofpd_s"}, {"set", {{"controller.kind", "sofpd_s"}}}},
            {{"name", "lopd_s"}, {"set", {{"controller.kind", "lopd_s"}}}}}}};
}

// Every one of `parts` appears in `text`.
void ExpectAll(const std::string& text, std::initializer_list<const char*> parts) {
  for (const char* p : parts) EXPECT_THAT(text, HasSubstr(p));
}

// `armbench model check` on a converted model, which must pass.
testing::CliResult CheckPasses(const std::string& model) {
  const auto c = testing::RunArmbench("model check " + Quote(model));
  EXPECT_EQ(c.exit_code, 0) << c.err;
  EXPECT_THAT(c.out, HasSubstr("ok: armbench can run this model"));
  return c;
}

void ExpectStudiesRun(const ScratchDir& dir, int n) {
  for (const auto& [name, doc] : {std::pair{"observer", ObserverScenario("imported.xml", n)},
                                  std::pair{"controller", ControllerScenario("imported.xml", n)}}) {
    const std::string file = dir / (std::string(name) + ".json");
    testing::WriteFile(file, doc.dump());
    const auto r = testing::RunArmbench("run " + Quote(file) + " --no-series --quiet --out " +
                                        Quote(dir / (std::string(name) + "_out")));
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.err;
  }
}

// The servo arm: every servo becomes a gear-1 motor keeping its name, with the limit of the
// joint's actuatorfrcrange (elbow) or the forcerange of the actuator's default class.
TEST(ModelImport, ServoArmImportsChecksAndRuns) {
  ScratchDir dir;
  const auto r = Import("servo_arm.xml", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectAll(r.out, {"actuator 1 'shoulder_pan_act' (position servo through "
                    "gainprm/biasprm) on joint 1 'shoulder_pan': replaced by a motor",
                    "joint 2 'shoulder_lift': motor 'shoulder_lift_act', gear 1, "
                    "|tau| <= 60 N m (from the forcerange -60 60",
                    "joint 3 'elbow': motor 'elbow_act', gear 1, |tau| <= 20 N m "
                    "(from the joint's actuatorfrcrange",
                    "integrator implicitfast -> implicit", "removed gravcomp", "removed resolution",
                    "keyframe 'home': ctrl dropped", "compiler: meshdir"});
  MjModelPtr m = LoadMjcf(dir / "imported.xml", "test");
  const ArmLayout L = ResolveArm(m.get(), "test");
  ASSERT_EQ(L.n, 3);
  EXPECT_DOUBLE_EQ(L.tau_max[0], 60);
  EXPECT_DOUBLE_EQ(L.tau_max[2], 20);
  EXPECT_EQ(m->nmesh, 2);  // the meshes still resolve from the output's directory
  ASSERT_EQ(m->nkey, 1);
  EXPECT_DOUBLE_EQ(m->key_qpos[2], 1.0);
  const auto c = CheckPasses(dir / "imported.xml");
  EXPECT_THAT(c.out, HasSubstr("joint 3 'elbow': hinge, axis (0 1 0) in body 'link3'"));
  EXPECT_THAT(c.out, HasSubstr("|tau| <= 20 N m"));
  EXPECT_THAT(c.out, HasSubstr("collidable body pairs: 0"));
  ExpectStudiesRun(dir, 3);
}

// The gripper arm: fingers welded (hand and finger bodies keep their mass), the tendon, the
// equality constraint, the finger sensors and the finger keyframe entries dropped.
TEST(ModelImport, GripperArmWeldsTheFingers) {
  ScratchDir dir;
  const auto r = Import("gripper_arm.xml", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectAll(r.out, {"joint 'finger_joint1' (slide, body 'left_finger'): welded",
                    "actuator 5 'actuator8' (position servo through gainprm/biasprm) "
                    "on tendon 'split': removed",
                    "tendon 'split' (fixed): dropped", "equality 'mimic' (joint): dropped",
                    "sensor 'finger_pos' (jointpos): dropped",
                    "sensor 'grip_force' (actuatorfrc): dropped"});
  EXPECT_THAT(r.out, Not(HasSubstr("sensor 'joint1_pos'")));
  EXPECT_THAT(r.out, HasSubstr("keyframe 'home': qpos kept for the 4 arm joints"));
  EXPECT_THAT(r.out, HasSubstr("joint 4 'joint4': motor 'actuator4', gear 1, |tau| <= 12 N m"));
  MjModelPtr m = LoadMjcf(dir / "imported.xml", "test");
  EXPECT_EQ(ResolveArm(m.get(), "test").n, 4);
  double mass = 0;
  for (int b = 0; b < m->nbody; ++b) mass += m->body_mass[b];
  EXPECT_DOUBLE_EQ(mass, 3 + 2 + 1.2 + 0.6 + 0.6 + 2 * 0.05);  // the source's bodies, all kept
  ASSERT_EQ(m->nkey, 1);
  EXPECT_DOUBLE_EQ(m->key_qpos[3], -1.5);
  const auto c = CheckPasses(dir / "imported.xml");
  EXPECT_THAT(c.out, HasSubstr("collidable body pairs: 0"));  // welded fingers: one body
  EXPECT_THAT(c.out, HasSubstr("MuJoCo's own stages"));       // bodies without joints
  ExpectStudiesRun(dir, 4);
  // kappa_g is computed for a 4-joint arm too, so C1 (bound (22)) is evaluated, not n/a.
  const json metrics = json::parse(testing::ReadFile(dir / "controller_out/metrics.json"));
  ASSERT_EQ(metrics["report"]["kappa_g"].size(), 4u);
  EXPECT_GT(metrics["report"]["kappa_g"][1].get<double>(), 0.0);
  for (const json& claim : metrics["report"]["claims"]) {
    if (claim["id"] == "C1") {
      EXPECT_THAT(claim["ours"].get<std::string>(), Not(HasSubstr("n/a")));
    }
  }
}

// model check on a model MuJoCo 2.2 loads but armbench cannot drive (slide-joint fingers, a
// servo, a tendon actuator): every reason at once, 1-based and named, exit 2; the fingers'
// geoms are a collidable pair.
TEST(ModelCheck, ListsEveryReason) {
  ScratchDir dir;
  testing::WriteFile(
      dir / "raw.xml",
      "<mujoco><worldbody><body name='l1'><joint name='j1'/><geom size='0.05' mass='1' "
      "contype='0' conaffinity='0'/><body name='left_finger' pos='0 0.05 0'><joint "
      "name='finger_joint1' type='slide'/><geom size='0.01'/></body><body name='right_finger' "
      "pos='0 -0.05 0'><joint name='finger_joint2' type='slide'/><geom size='0.01'/></body>"
      "</body></worldbody><tendon><fixed name='split'><joint joint='finger_joint1' coef='1'/>"
      "</fixed></tendon><actuator><position name='servo1' joint='j1' kp='10'/><general "
      "name='grip' tendon='split'/></actuator></mujoco>");
  const auto c = testing::RunArmbench("model check " + Quote(dir / "raw.xml"));
  EXPECT_EQ(c.exit_code, 2);
  ExpectAll(c.err, {"joint 2 'finger_joint1' is a slide joint, not a hinge",
                    "joint 3 'finger_joint2' is a slide joint",
                    "actuator 1 'servo1' on joint 1 'j1' is a servo",
                    "actuator 2 'grip' does not act on a joint", "armbench model import"});
  EXPECT_THAT(c.out, HasSubstr("'left_finger' - 'right_finger': 1 geom pair"));
}

// A Menagerie-style file MuJoCo 2.2 cannot load: the load error, and what translates it.
TEST(ModelCheck, PointsAnUnloadableModelToImport) {
  const auto c = testing::RunArmbench("model check " + Quote(TestModel("gripper_arm.xml")));
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_THAT(c.err, HasSubstr("unrecognized attribute: 'dampratio'"));
  EXPECT_THAT(c.err, HasSubstr("armbench model import"));
}

// --torque-limit elbow=7.5 replaces that joint's limit and says so; a joint name that is not an
// arm joint is refused (exit 2) with the list of arm joints.
TEST(ModelImport, TorqueLimitOverrides) {
  ScratchDir dir;
  const auto r = Import("servo_arm.xml", dir, "--torque-limit elbow=7.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("|tau| <= 7.5 N m (given by --torque-limit)"));
  const auto bad = Import("servo_arm.xml", dir, "--torque-limit wrist=3");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("no arm joint named 'wrist'; arm joints: shoulder_pan, "
                                 "shoulder_lift, elbow"));
}

// armbench init: an observer and a controller scenario sized to the imported 4-joint arm, with
// the excitation inside every joint's range, that run (2 s here); an existing file is never
// overwritten (exit 2, "exists").
TEST(Init, WritesRunnableScenarios) {
  ScratchDir dir;
  ASSERT_EQ(Import("gripper_arm.xml", dir).exit_code, 0);
  MjModelPtr m = LoadMjcf(dir / "imported.xml", "test");
  for (const std::string study : {"observer", "controller"}) {
    const std::string file = dir / (study + ".json");
    const auto r = testing::RunArmbench("init --model " + Quote(dir / "imported.xml") +
                                        " --study " + study + " -o " + Quote(file));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const json s = json::parse(testing::ReadFile(file));
    EXPECT_EQ(s["model"], "imported.xml");
    const json& ref = s["reference"];
    for (int j = 0; j < 4; ++j) {
      double lo = ref.value("offset", json::array({0, 0, 0, 0}))[j].get<double>(), hi = lo;
      if (study == "observer") {
        double sum = 0;
        for (const auto& a : ref["amplitude"][j]) sum += a.get<double>();
        lo -= sum, hi += sum;
      } else {
        lo = hi = ref["q"][j].get<double>();
      }
      EXPECT_GT(lo, m->jnt_range[2 * j]) << study << " joint " << j + 1;
      EXPECT_LT(hi, m->jnt_range[2 * j + 1]) << study << " joint " << j + 1;
    }
    const auto run =
        testing::RunArmbench("run " + Quote(file) + " --set duration=2 --no-series --quiet --out " +
                             Quote(dir / (study + "_out")));
    EXPECT_EQ(run.exit_code, 0) << study << ": " << run.err;
    const auto again = testing::RunArmbench("init --model " + Quote(dir / "imported.xml") +
                                            " --study " + study + " -o " + Quote(file));
    EXPECT_EQ(again.exit_code, 2);
    EXPECT_THAT(again.err, HasSubstr("exists"));
  }
}

// The 6-joint Table 2 scenario on the imported 4-joint arm: every per-joint field sized for
// the other arm in one line, not one per attempt.
TEST(ModelImport, ListsEveryWrongLength) {
  ScratchDir dir;
  ASSERT_EQ(Import("gripper_arm.xml", dir).exit_code, 0);
  const auto r = testing::RunArmbench(
      "validate " + Quote(std::string(ARMBENCH_SOURCE_DIR) + "/scenarios/er3_table2.json") +
      " --set model=" + Quote(dir / "imported.xml"));
  EXPECT_EQ(r.exit_code, 2);
  ExpectAll(r.err,
            {"model's 4", "plant.friction.coulomb (6 values)", "plant.friction.offset (6 values)",
             "reference.offset (6 values)", "reference.amplitude (6 rows)",
             "reference.phase (6 rows)", "controller.kp (6 values)", "controller.kd (6 values)"});
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// Structures that cannot become one serial chain of hinges: one line each, nothing written.
struct Refusal {
  const char* label;
  const char* bodies;
  const char* expected;
};

class ModelImportRefuses : public ::testing::TestWithParam<Refusal> {};

// A branched tree, a floating base or a ball joint on the arm: exit 2 with one line naming the
// structure, and no output file written.
TEST_P(ModelImportRefuses, WithOneLine) {
  ScratchDir dir;
  const std::string in = dir / "in.xml";
  testing::WriteFile(
      in, std::string("<mujoco><worldbody>") + GetParam().bodies + "</worldbody></mujoco>");
  const auto r =
      testing::RunArmbench("model import " + Quote(in) + " -o " + Quote(dir / "out.xml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(GetParam().expected));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.xml"));
}

#define LINK "<geom size='0.05' mass='1'/>"
INSTANTIATE_TEST_SUITE_P(
    Structures, ModelImportRefuses,
    ::testing::Values(
        Refusal{"branched",
                "<body name='left'><joint name='a1'/>" LINK "<body><joint name='a2'/>" LINK
                "</body></body><body name='right'><joint name='b1'/>" LINK
                "<body><joint name='b2'/>" LINK "</body></body>",
                "branched tree: the world carries 2 jointed branches ('left' (2 joints), "
                "'right' (2 joints))"},
        Refusal{"floating",
                "<body name='base'><freejoint/>" LINK "<body><joint/>" LINK "</body></body>",
                "floating base: body 'base' has a free joint"},
        Refusal{"ball",
                "<body name='l1'><joint name='h'/>" LINK
                "<body name='l2'><joint name='shoulder' type='ball'/>" LINK "</body></body>",
                "ball joint 'shoulder' in body 'l2' on the arm"}),
    [](const auto& info) { return std::string(info.param.label); });

}  // namespace
}  // namespace armbench::test_model_import
