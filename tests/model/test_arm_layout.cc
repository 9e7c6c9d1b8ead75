// SPDX-License-Identifier: MIT
// ResolveArm (model/arm_model.h): which MJCF models have the armbench shape (n hinge joints,
// one plain gear-1 motor each), and that every rejection names the origin and the problem.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.h"
#include "model/arm_model.h"

namespace armbench::test_arm_layout {
namespace {

using testing::HasSubstr;

// A model with the given <body> contents (joints, geoms) and <actuator> contents.
std::string Model(const std::string& bodies, const std::string& actuators) {
  return "<mujoco><option timestep='0.001' integrator='Euler'/><worldbody>" + bodies +
         "</worldbody><actuator>" + actuators + "</actuator></mujoco>";
}

const char kLink[] = "<geom type='capsule' fromto='0 0 0 0 0 -0.3' size='0.02' mass='1'/>";

std::string TwoHinges() {
  return std::string("<body name='a'><joint name='j1' type='hinge' axis='0 1 0'/>") + kLink +
         "<body name='b' pos='0 0 -0.3'><joint name='j2' type='hinge' axis='0 1 0'/>" + kLink +
         "</body></body>";
}

// Runs ResolveArm on the inline model and returns the error message ("" if accepted).
std::string Rejection(const std::string& xml) {
  MjModelPtr m = LoadMjcfString(xml);
  try {
    ResolveArm(m.get(), "inline.xml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A one-hinge pendulum with one motor is an arm: n = 1, the joint's name, and tau_max the
// smaller of |lower| and |upper| of an asymmetric ctrlrange (2.5 of -4..2.5).
TEST(ArmLayout, AcceptsOneDofPendulum) {
  MjModelPtr m = LoadMjcfString(Model(
      std::string("<body><joint name='swing' type='hinge' axis='0 1 0'/>") + kLink + "</body>",
      "<motor joint='swing' gear='1' ctrllimited='true' ctrlrange='-4 2.5'/>"));
  const ArmLayout L = ResolveArm(m.get(), "pendulum");
  ASSERT_EQ(L.n, 1);
  EXPECT_EQ(L.joint_names[0], "swing");
  EXPECT_EQ(L.actuator_of_joint[0], 0);
  EXPECT_DOUBLE_EQ(L.tau_max[0], 2.5);  // the smaller of |lower| and |upper|
}

// A motor without ctrlrange gives an infinite tau_max, not 0 or a made-up number.
TEST(ArmLayout, UnlimitedMotorInfiniteLimit) {
  MjModelPtr m = LoadMjcfString(
      Model(std::string("<body><joint name='swing' type='hinge'/>") + kLink + "</body>",
            "<motor joint='swing' gear='1'/>"));
  EXPECT_TRUE(std::isinf(ResolveArm(m.get(), "pendulum").tau_max[0]));
}

// Motors listed in the order j2, j1 are mapped to their joints: actuator_of_joint = (1, 0) and
// each joint gets its own motor's limit (7 and 3).
TEST(ArmLayout, ActuatorsOutOfJointOrder) {
  MjModelPtr m = LoadMjcfString(Model(TwoHinges(),
                                      "<motor joint='j2' ctrllimited='true' ctrlrange='-3 3'/>"
                                      "<motor joint='j1' ctrllimited='true' ctrlrange='-7 7'/>"));
  const ArmLayout L = ResolveArm(m.get(), "two");
  EXPECT_EQ(L.actuator_of_joint[0], 1);
  EXPECT_EQ(L.actuator_of_joint[1], 0);
  EXPECT_DOUBLE_EQ(L.tau_max[0], 7);
  EXPECT_DOUBLE_EQ(L.tau_max[1], 3);
}

// A slide joint is refused with the file name and the joint, 1-based and named.
TEST(ArmLayout, RejectsSlideJoint) {
  const std::string why = Rejection(
      Model(std::string("<body><joint name='rail' type='slide' axis='1 0 0'/>") + kLink + "</body>",
            "<motor joint='rail'/>"));
  EXPECT_THAT(why, HasSubstr("inline.xml"));
  // 1-based and named, as every model message.
  EXPECT_THAT(why, HasSubstr("joint 1 'rail' is a slide joint, not a hinge"));
}

// A free joint (floating base) is refused with the file name and the joint, 1-based and named.
TEST(ArmLayout, RejectsFreeJoint) {
  const std::string why =
      Rejection(Model(std::string("<body><freejoint name='float'/>") + kLink + "</body>", ""));
  EXPECT_THAT(why, HasSubstr("inline.xml"));
  EXPECT_THAT(why, HasSubstr("joint 1 'float' is a free joint (floating base), not a hinge"));
}

// Two joints and one motor is refused with the count expected and got, and the joint without.
TEST(ArmLayout, RejectsMissingActuator) {
  const std::string why = Rejection(Model(TwoHinges(), "<motor joint='j1'/>"));
  EXPECT_THAT(why, HasSubstr("inline.xml"));
  EXPECT_THAT(why, HasSubstr("one motor actuator per joint (2), got 1"));
  EXPECT_THAT(why, HasSubstr("without one: joint 2 'j2'"));
}

// A motor with gear 100 is refused naming the actuator, its joint and the gear.
TEST(ArmLayout, RejectsGearOtherThanOne) {
  const std::string why =
      Rejection(Model(TwoHinges(), "<motor joint='j1'/><motor joint='j2' gear='100'/>"));
  EXPECT_THAT(why, HasSubstr("actuator 2 (unnamed) on joint 2 'j2' has gear 100"));
}

// Two motors on one joint is refused with the file name, the joint and the count.
TEST(ArmLayout, RejectsTwoActuatorsOnOneJoint) {
  const std::string why = Rejection(Model(TwoHinges(), "<motor joint='j1'/><motor joint='j1'/>"));
  EXPECT_THAT(why, HasSubstr("inline.xml"));
  EXPECT_THAT(why, HasSubstr("joint 1 'j1' has 2 actuators"));
}

// A <position> servo is refused naming the actuator and its joint, and points to
// `armbench model import`, which converts servos to motors.
TEST(ArmLayout, RejectsPositionServo) {
  const std::string why =
      Rejection(Model(TwoHinges(), "<motor joint='j1'/><position joint='j2' kp='10'/>"));
  EXPECT_THAT(why, HasSubstr("actuator 2 (unnamed) on joint 2 'j2' is a servo"));
  EXPECT_THAT(why, HasSubstr("armbench model import"));
}

// Every reason at once, on one line: a slide joint and a servo are both named.
TEST(ArmLayout, ListsEveryReasonAtOnce) {
  const std::string why =
      Rejection(Model(std::string("<body><joint name='rail' type='slide'/>") + kLink +
                          "<body><joint name='j2'/>" + kLink + "</body></body>",
                      "<motor joint='rail'/><position joint='j2' kp='10'/>"));
  EXPECT_THAT(why, HasSubstr("joint 1 'rail' is a slide joint"));
  EXPECT_THAT(why, HasSubstr("actuator 2 (unnamed) on joint 2 'j2' is a servo"));
  EXPECT_EQ(why.find('\n'), std::string::npos);
}

}  // namespace
}  // namespace armbench::test_arm_layout
