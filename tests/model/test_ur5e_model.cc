// SPDX-License-Identifier: MIT
// models/ur5e.xml against Universal Robots' published UR5e parameters (the table the model's
// comment cites): the flange and every hinge lie where the standard-DH table puts them, each
// link's mass and centre of mass (in its DH frame) are the published ones, and the torque limits
// cover gravity.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "build_info.h"
#include "model/arm_model.h"
#include "model/dh.h"
#include "model/gravity_bound.h"
#include "model/nominal_dynamics.h"

namespace armbench::test_ur5e_model {
namespace {

const std::string kUr5ePath = std::string(ARMBENCH_SOURCE_DIR) + "/models/ur5e.xml";

// [UR-DH] of models/ur5e.xml: (a, alpha, d, theta offset) per joint, and mass and COM in {i}.
const DhTable kUr5eDh = {{0, kHalfPi, 0.1625, 0}, {-0.425, 0, 0, 0},        {-0.3922, 0, 0, 0},
                         {0, kHalfPi, 0.1333, 0}, {0, -kHalfPi, 0.0997, 0}, {0, 0, 0.0996, 0}};
constexpr double kMass[6] = {3.761, 8.058, 2.846, 1.37, 1.3, 0.365};
const Eigen::Vector3d kCom[6] = {{0, -0.02561, 0.00193}, {0.2125, 0, 0.11336}, {0.15, 0.0, 0.0265},
                                 {0, -0.0018, 0.01634},  {0, 0.0018, 0.01634}, {0, 0, -0.001159}};

Eigen::Vector3d Vec3(const mjtNum* p) { return Eigen::Vector3d(p[0], p[1], p[2]); }

// At 200 random q: the flange site is DH frame {6}, every body's COM is the published COM taken
// through DH frame {i}, and every MuJoCo hinge lies on its DH joint axis (to 1e-9); the link
// masses are the published ones.
TEST(Ur5eModel, PublishedKinematicsAndCom) {
  MjModelPtr m = LoadMjcf(kUr5ePath, "test");
  MjDataPtr d(mj_makeData(m.get()));
  const int site = mj_name2id(m.get(), mjOBJ_SITE, "flange");
  ASSERT_GE(site, 0);
  std::mt19937 rng(5);
  double worst_pos = 0, worst_com = 0, worst_axis = 0;
  for (int k = 0; k < 200; ++k) {
    Eigen::VectorXd q(6);
    for (int j = 0; j < 6; ++j)
      q[j] =
          std::uniform_real_distribution<double>(m->jnt_range[2 * j], m->jnt_range[2 * j + 1])(rng);
    for (int j = 0; j < 6; ++j) d->qpos[j] = q[j];
    mj_kinematics(m.get(), d.get());
    mj_comPos(m.get(), d.get());
    const auto frames = StandardDhFrames(kUr5eDh, q);
    worst_pos =
        std::max(worst_pos, (Vec3(d->site_xpos + 3 * site) - frames[6].translation()).norm());
    for (int i = 0; i < 6; ++i)  // body i + 1 is link i + 1
      worst_com =
          std::max(worst_com, (Vec3(d->xipos + 3 * (i + 1)) - frames[i + 1] * kCom[i]).norm());
    const auto axes = DhJointAxes(DhConvention::kStandard, kUr5eDh, q);
    for (int j = 0; j < 6; ++j) {
      worst_axis = std::max(worst_axis, (Vec3(d->xaxis + 3 * j) - axes[j].direction).norm());
      const Eigen::Vector3d p = Vec3(d->xanchor + 3 * j);
      worst_axis = std::max(worst_axis, (p - axes[j].point).cross(axes[j].direction).norm());
    }
  }
  EXPECT_LT(worst_pos, 1e-9);
  EXPECT_LT(worst_com, 1e-9);
  EXPECT_LT(worst_axis, 1e-9);
  for (int i = 0; i < 6; ++i) EXPECT_DOUBLE_EQ(m->body_mass[i + 1], kMass[i]) << "link " << i + 1;
}

// The armbench shape, the published torque limits (150 N m x 3, 28 N m x 3), and gravity
// (61.7 N m at the shoulder, values quoted in models/ur5e.xml) at most half of each limit.
TEST(Ur5eModel, LimitsPublishedCoverGravity) {
  MjModelPtr m = LoadMjcf(kUr5ePath, "test");
  const ArmLayout L = ResolveArm(m.get(), "ur5e");
  ASSERT_EQ(L.n, 6);
  const double published[6] = {150, 150, 150, 28, 28, 28};
  for (int j = 0; j < 6; ++j) EXPECT_EQ(L.tau_max[j], published[j]) << "joint " << j + 1;
  NominalDynamics dyn(std::move(m), FrictionParams::Zero(6));
  const Eigen::VectorXd bound = GravityBounds(dyn, 9);
  EXPECT_NEAR(bound[0], 0.0, 1e-9);  // vertical first axis
  EXPECT_NEAR(bound[1], 61.7, 0.1);  // shoulder, arm stretched out
  for (int j = 0; j < 6; ++j) EXPECT_LE(bound[j], 0.5 * L.tau_max[j]) << "joint " << j + 1;
}

}  // namespace
}  // namespace armbench::test_ur5e_model
