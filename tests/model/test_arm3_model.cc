// SPDX-License-Identifier: MIT
// models/arm3.xml against controller paper section 4: gravity bounds kappa_g, damping D,
// tau_max, a vertical first joint, and a contact-free path from q = 0 to q_d = [pi pi pi].
#include <gtest/gtest.h>
#include "build_info.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "model/arm_model.h"
#include "model/gravity_bound.h"
#include "model/nominal_dynamics.h"

namespace armbench::test_arm3_model {
namespace {

const std::string kArm3Path = std::string(ARMBENCH_SOURCE_DIR) + "/models/arm3.xml";
constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;

NominalDynamics Arm3Dynamics() {
  return NominalDynamics(LoadMjcf(kArm3Path, "test"), FrictionParams::Zero(3));
}

// Property 3, eq. (8): kappa_g = [0, 3.085, 0.990] N m (section 4, simulation 1).
TEST(Arm3Model, GravityBoundsAreThePapersKappaG) {
  NominalDynamics dyn = Arm3Dynamics();
  const Eigen::VectorXd kappa = GravityBounds(dyn, 73);
  EXPECT_NEAR(kappa[0], 0.0, 1e-9);
  EXPECT_NEAR(kappa[1], 3.085, 1e-6);  // the design hits the printed values to ~2e-8
  EXPECT_NEAR(kappa[2], 0.990, 1e-6);
}

// MuJoCo's gravity vector equals the closed form the bounds in arm3.xml are derived from, to
// 1e-12 at 50 configurations, and the hand-computed bounds from its masses are 0.990 and 3.085.
TEST(Arm3Model, GravityMatchesClosedForm) {
  NominalDynamics dyn = Arm3Dynamics();
  const mjModel* m = dyn.model();
  const double m2 = m->body_mass[2], m3 = m->body_mass[3];
  const double l2 = 0.2, lc2 = 0.1, lc3 = 0.15;
  Eigen::VectorXd g(3);
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector3d q(0.37 * k - 3.0, std::sin(1.3 * k) * 3.0, std::cos(0.7 * k) * 3.0);
    dyn.Gravity(q, g);
    const double g3 = m3 * lc3 * kG * std::cos(q[1] + q[2]);
    const double g2 = (m2 * lc2 + m3 * l2) * kG * std::cos(q[1]) + g3;
    EXPECT_NEAR(g[0], 0.0, 1e-12);
    EXPECT_NEAR(g[1], g2, 1e-12);
    EXPECT_NEAR(g[2], g3, 1e-12);
  }
  // Hand-computed bounds from the masses in the file: m3 lc3 g and (m2 lc2 + m3 (l2 + lc3)) g.
  EXPECT_NEAR(m3 * lc3 * kG, 0.990, 1e-6);
  EXPECT_NEAR((m2 * lc2 + m3 * (l2 + lc3)) * kG, 3.085, 1e-6);
}

// arm3.xml as section 4 states it (joint 1 vertical, joints 2 and 3 horizontal and parallel,
// D = diag(0.193, 0.852, 1.524), tau_max = (50, 30, 30)), with no joint limits, armature,
// frictionloss or collisions, dt = 1 ms Euler, and its camera, flange site, floor and light.
TEST(Arm3Model, AxesDampingAndLimits) {
  MjModelPtr m = LoadMjcf(kArm3Path, "test");
  const ArmLayout L = ResolveArm(m.get(), "arm3.xml");
  ASSERT_EQ(L.n, 3);
  MjDataPtr d(mj_makeData(m.get()));
  d->qpos[0] = 0.4;
  d->qpos[1] = -1.1;
  d->qpos[2] = 2.0;
  mj_kinematics(m.get(), d.get());
  // Joint 1 vertical; joints 2 and 3 horizontal and parallel (pitch), at any configuration.
  EXPECT_NEAR(d->xaxis[2], 1.0, 1e-12);
  for (int j = 1; j < 3; ++j) EXPECT_NEAR(d->xaxis[3 * j + 2], 0.0, 1e-12);
  const Eigen::Vector3d a2(d->xaxis + 3), a3(d->xaxis + 6);
  EXPECT_LT(a2.cross(a3).norm(), 1e-12);

  const double damping[3] = {0.193, 0.852, 1.524};  // D = diag(0.193, 0.852, 1.524)
  const double tau_max[3] = {50, 30, 30};
  for (int j = 0; j < 3; ++j) {
    EXPECT_EQ(L.joint_names[j], "j" + std::to_string(j + 1));
    EXPECT_EQ(L.actuator_of_joint[j], j);
    EXPECT_DOUBLE_EQ(m->dof_damping[j], damping[j]);
    EXPECT_DOUBLE_EQ(L.tau_max[j], tau_max[j]);
    EXPECT_FALSE(m->jnt_limited[j]);
    EXPECT_EQ(m->dof_armature[j], 0.0);
    EXPECT_EQ(m->dof_frictionloss[j], 0.0);
  }
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.001);
  EXPECT_EQ(m->opt.integrator, mjINT_EULER);
  for (int g = 0; g < m->ngeom; ++g) {
    EXPECT_EQ(m->geom_contype[g], 0);
    EXPECT_EQ(m->geom_conaffinity[g], 0);
  }
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_CAMERA, "front"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_SITE, "flange"), 0);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, "floor"), 0);
  EXPECT_GE(m->nlight, 1);
}

// PD + gravity compensation, tau = G(q) - Kp (q - q_d) - Kd qd, clipped by ctrlrange, from
// q = 0 to the paper's q_d = [pi pi pi]: nothing collides and the set point is reached.
TEST(Arm3Model, PdGravityReachesSetPoint) {
  MjModelPtr m = LoadMjcf(kArm3Path, "test");
  MjDataPtr d(mj_makeData(m.get()));
  NominalDynamics dyn = Arm3Dynamics();
  const Eigen::Vector3d qd(kPi, kPi, kPi), kp(20, 15, 10), kd(3, 2, 0.5);
  Eigen::VectorXd q(3), g(3);
  int max_contacts = 0;
  double max_ctrl_ratio = 0;
  for (int step = 0; step < 5000; ++step) {
    for (int j = 0; j < 3; ++j) q[j] = d->qpos[j];
    dyn.Gravity(q, g);
    for (int j = 0; j < 3; ++j) {
      d->ctrl[j] = g[j] - kp[j] * (q[j] - qd[j]) - kd[j] * d->qvel[j];
      max_ctrl_ratio =
          std::max(max_ctrl_ratio, std::fabs(d->ctrl[j]) / m->actuator_ctrlrange[2 * j + 1]);
    }
    mj_step(m.get(), d.get());
    max_contacts = std::max(max_contacts, d->ncon);
  }
  EXPECT_EQ(max_contacts, 0);
  EXPECT_GT(max_ctrl_ratio, 0.5);  // the move is not trivial: it uses a good part of tau_max
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(d->qpos[j], kPi, 1e-2) << "joint " << j + 1;
    EXPECT_NEAR(d->qvel[j], 0.0, 1e-2) << "joint " << j + 1;
  }
}

}  // namespace
}  // namespace armbench::test_arm3_model
