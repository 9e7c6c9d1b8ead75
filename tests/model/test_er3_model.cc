// SPDX-License-Identifier: MIT
// models/er3.xml against observer paper Table 1: the model's kinematics equal the standard-DH
// reading of the table, the literal modified-DH reading is not an articulated arm, and the
// model has the armbench shape with the documented inertial and limit choices.
#include <gtest/gtest.h>
#include "build_info.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "model/arm_model.h"
#include "model/dh.h"
#include "model/gravity_bound.h"
#include "model/nominal_dynamics.h"

namespace armbench::test_er3_model {
namespace {

const std::string kEr3Path = std::string(ARMBENCH_SOURCE_DIR) + "/models/er3.xml";
constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix3d SiteRotation(const mjData* d, int site) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = d->site_xmat[9 * site + 3 * r + c];  // row-major
  return R;
}

Eigen::Vector3d Vec3(const mjtNum* p) { return Eigen::Vector3d(p[0], p[1], p[2]); }

// Random configurations inside the model's joint ranges.
std::vector<Eigen::VectorXd> RandomConfigurations(const mjModel* m, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Eigen::VectorXd> qs;
  for (int k = 0; k < count; ++k) {
    Eigen::VectorXd q(m->nq);
    for (int j = 0; j < m->nq; ++j) {
      std::uniform_real_distribution<double> u(m->jnt_range[2 * j], m->jnt_range[2 * j + 1]);
      q[j] = u(rng);
    }
    qs.push_back(q);
  }
  return qs;
}

double Distance(const JointAxis& a, const Eigen::Vector3d& p) {
  return (p - a.point).cross(a.direction).norm();
}

// One DH link (a = 1, alpha = pi/2, d = 2, theta = pi/2) in the standard and in the modified
// convention gives the translation and rotation computed by hand, to 1e-15.
TEST(DhKinematics, SingleLinksMatchHandComputed) {
  const DhRow row{1.0, kPi / 2, 2.0, 0.0};
  // Standard: RotZ(pi/2) TransZ(2) TransX(1) RotX(pi/2) moves the origin to RotZ(pi/2)(1, 0, 2).
  const Eigen::Isometry3d s = StandardDhLink(row, kPi / 2);
  EXPECT_LT((s.translation() - Eigen::Vector3d(0, 1, 2)).norm(), 1e-15);
  Eigen::Matrix3d s_rot;  // RotZ(pi/2) RotX(pi/2): x -> y, y -> z, z -> x
  s_rot << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  EXPECT_LT((s.linear() - s_rot).cwiseAbs().maxCoeff(), 1e-15);
  // Modified: RotX(pi/2) TransX(1) RotZ(pi/2) TransZ(2) moves it to RotX(pi/2)(1, 0, 2).
  const Eigen::Isometry3d m = ModifiedDhLink(row, kPi / 2);
  EXPECT_LT((m.translation() - Eigen::Vector3d(1, -2, 0)).norm(), 1e-15);
  Eigen::Matrix3d m_rot;  // RotX(pi/2) RotZ(pi/2): x -> z, y -> -x, z -> -y
  m_rot << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  EXPECT_LT((m.linear() - m_rot).cwiseAbs().maxCoeff(), 1e-15);
}

// Table 1 read as standard DH puts the ER3 flange at q = 0 at (0.374, 0, 0.6995) with its z
// axis along +x (the L shape: column and upper arm up, forearm forward), to 1e-12.
TEST(DhKinematics, Er3ZeroPoseIsLShape) {
  // q = 0: column 0.3675 + upper arm 0.295 + elbow offset 0.037 up, forearm 0.2955 + flange
  // 0.0785 along +x.
  const auto frames = StandardDhFrames(Er3DhTable(), Eigen::VectorXd::Zero(6));
  ASSERT_EQ(frames.size(), 7u);
  EXPECT_LT((frames[6].translation() - Eigen::Vector3d(0.374, 0, 0.6995)).norm(), 1e-12);
  EXPECT_LT((frames[6].linear().col(2) - Eigen::Vector3d::UnitX()).norm(), 1e-12);
}

// (a) At 250 random q the model's flange site is the standard-DH flange frame {6} (world = base
// frame {0}) and every hinge lies on its DH joint axis, position and rotation to 1e-9.
TEST(Er3Model, FlangeMatchesStandardDh) {
  MjModelPtr m = LoadMjcf(kEr3Path, "test");
  MjDataPtr d(mj_makeData(m.get()));
  const int site = mj_name2id(m.get(), mjOBJ_SITE, "flange");
  ASSERT_GE(site, 0);
  double worst_pos = 0, worst_rot = 0, worst_elem = 0, worst_axis = 0;
  for (const Eigen::VectorXd& q : RandomConfigurations(m.get(), 250, 7)) {
    for (int j = 0; j < 6; ++j) d->qpos[j] = q[j];
    mj_kinematics(m.get(), d.get());
    const auto frames = StandardDhFrames(Er3DhTable(), q);
    const Eigen::Matrix3d R = SiteRotation(d.get(), site);
    worst_pos =
        std::max(worst_pos, (Vec3(d->site_xpos + 3 * site) - frames[6].translation()).norm());
    worst_elem = std::max(worst_elem, (R - frames[6].linear()).cwiseAbs().maxCoeff());
    worst_rot = std::max(worst_rot, Eigen::AngleAxisd(R.transpose() * frames[6].linear()).angle());
    // Every hinge too: MuJoCo's joint axis and anchor lie on the DH joint axis.
    const auto axes = DhJointAxes(DhConvention::kStandard, Er3DhTable(), q);
    for (int j = 0; j < 6; ++j) {
      worst_axis = std::max(worst_axis, (Vec3(d->xaxis + 3 * j) - axes[j].direction).norm());
      worst_axis = std::max(worst_axis, Distance(axes[j], Vec3(d->xanchor + 3 * j)));
    }
  }
  EXPECT_LT(worst_pos, 1e-9);
  EXPECT_LT(worst_elem, 1e-9);
  EXPECT_LT(worst_rot, 1e-9);
  EXPECT_LT(worst_axis, 1e-9);
}

// (b) Table 1 read literally as modified DH is no arm (joint 1 horizontal, joint 2 parallel to
// it, joints 5 and 6 one line); read as standard DH it has a vertical joint 1, a shoulder, a
// parallel elbow and a spherical wrist, reach 0.671 m.
TEST(Er3Model, ModifiedDhIsNotAnArm) {
  const DhTable table = Er3DhTable();
  MjModelPtr m = LoadMjcf(kEr3Path, "test");
  for (const Eigen::VectorXd& q : RandomConfigurations(m.get(), 20, 3)) {
    const auto mod = DhJointAxes(DhConvention::kModified, table, q);
    // Joint 1 is horizontal in the base frame, although d_1 = 0.3675 is the column height.
    EXPECT_LT(std::fabs(mod[0].direction.z()), 1e-12);
    // alpha_1 = 0: joint 2 is parallel to joint 1 (0.295 apart), so joint 2 is no shoulder.
    EXPECT_LT(mod[0].direction.cross(mod[1].direction).norm(), 1e-12);
    EXPECT_NEAR(Distance(mod[0], mod[1].point), 0.295, 1e-12);
    // alpha_5 = a_5 = 0: joints 5 and 6 are the same line, so the arm has only 5 usable DOF.
    EXPECT_LT(mod[4].direction.cross(mod[5].direction).norm(), 1e-12);
    EXPECT_LT(Distance(mod[4], mod[5].point), 1e-12);

    const auto std_axes = DhJointAxes(DhConvention::kStandard, table, q);
    // Standard reading: vertical joint 1, shoulder 2 perpendicular to it at height 0.3675,
    // elbow 3 parallel to the shoulder, wrist axes 4, 5, 6 through one point.
    EXPECT_LT((std_axes[0].direction - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
    EXPECT_LT(std::fabs(std_axes[0].direction.dot(std_axes[1].direction)), 1e-12);
    EXPECT_NEAR(std_axes[1].point.z(), 0.3675, 1e-12);
    EXPECT_LT(std_axes[1].direction.cross(std_axes[2].direction).norm(), 1e-12);
    EXPECT_LT(Distance(std_axes[3], std_axes[4].point), 1e-12);
    EXPECT_LT(Distance(std_axes[5], std_axes[4].point), 1e-12);
    EXPECT_GT(std_axes[3].direction.cross(std_axes[4].direction).norm(), 1 - 1e-12);
  }
  // Reach of the standard reading: shoulder to flange fully stretched.
  const double reach = 0.295 + std::hypot(0.037, 0.2955) + 0.0785;
  EXPECT_NEAR(reach, 0.671, 1e-3);
}

// er3.xml has the armbench shape (6 hinges j1..j6, one motor each) with the documented torque
// limits and joint ranges, no damping or frictionloss (friction is the scenario's), the stated
// armatures, dt = 1 ms Euler, no collisions, and the floor, camera and light.
TEST(Er3Model, ShapeAndDocumentedLimits) {
  MjModelPtr m = LoadMjcf(kEr3Path, "test");
  const ArmLayout L = ResolveArm(m.get(), "er3.xml");
  ASSERT_EQ(L.n, 6);
  const double tau_max[6] = {120, 120, 50, 25, 25, 20};
  const double range_deg[6] = {170, 135, 150, 170, 120, 360};
  for (int j = 0; j < 6; ++j) {
    EXPECT_EQ(L.joint_names[j], "j" + std::to_string(j + 1));
    EXPECT_EQ(L.actuator_of_joint[j], j);
    EXPECT_TRUE(std::isfinite(L.tau_max[j]));
    EXPECT_DOUBLE_EQ(L.tau_max[j], tau_max[j]);
    EXPECT_TRUE(m->jnt_limited[j]);
    EXPECT_NEAR(m->jnt_range[2 * j + 1], range_deg[j] * kPi / 180, 1e-12);
    EXPECT_NEAR(m->jnt_range[2 * j], -range_deg[j] * kPi / 180, 1e-12);
    EXPECT_EQ(m->dof_damping[j], 0.0);  // friction comes from the scenario, eq. (2)
    EXPECT_EQ(m->dof_frictionloss[j], 0.0);
    EXPECT_GT(m->dof_armature[j], 0.01);
  }
  EXPECT_DOUBLE_EQ(m->dof_armature[0], 0.3744);  // 2.6e-5 kg m^2 * 120^2
  EXPECT_DOUBLE_EQ(m->dof_armature[5], 0.0416);  // 6.5e-6 kg m^2 * 80^2
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.001);
  EXPECT_EQ(m->opt.integrator, mjINT_EULER);
  EXPECT_DOUBLE_EQ(m->opt.gravity[2], -9.81);
  for (int g = 0; g < m->ngeom; ++g) {
    EXPECT_EQ(m->geom_contype[g], 0) << "geom " << g;
    EXPECT_EQ(m->geom_conaffinity[g], 0) << "geom " << g;
  }
  const int floor = mj_name2id(m.get(), mjOBJ_GEOM, "floor");
  ASSERT_GE(floor, 0);
  EXPECT_EQ(m->geom_type[floor], mjGEOM_PLANE);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_CAMERA, "front"), 0);
  EXPECT_GE(m->nlight, 1);
}

// The links weigh 21.1 kg (inside the stated 20-30 kg), and at 100 random q the mass matrix is
// symmetric to 1e-12 with every eigenvalue above 0.01 (Cholesky of M - 0.01 I succeeds).
TEST(Er3Model, MassAndMassMatrix) {
  MjModelPtr m = LoadMjcf(kEr3Path, "test");
  double total = 0;
  for (int b = 1; b < m->nbody; ++b) total += m->body_mass[b];
  EXPECT_NEAR(total, 21.1, 1e-9);
  EXPECT_GE(total, 20.0);
  EXPECT_LE(total, 30.0);

  NominalDynamics dyn(LoadMjcf(kEr3Path, "test"), FrictionParams::Zero(6));
  Eigen::MatrixXd M(6, 6);
  for (const Eigen::VectorXd& q : RandomConfigurations(m.get(), 100, 11)) {
    dyn.MassMatrix(q, M);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    // Positive definite with a margin: M - 0.01 I has a Cholesky factor, i.e. every eigenvalue
    // of M exceeds 0.01 (the armatures alone give at least 0.0416).
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success);
    const Eigen::MatrixXd shifted = M - 0.01 * Eigen::MatrixXd::Identity(6, 6);
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(shifted).info(), Eigen::Success);
  }
}

// The ctrlrange reasoning in er3.xml: each limit is at least twice the worst static gravity
// torque with a 3 kg point payload at the flange (the bounds quoted in the file, to 0.05 N m).
TEST(Er3Model, LimitsCoverPayloadGravity) {
  std::ifstream in(kEr3Path);
  std::stringstream buf;
  buf << in.rdbuf();
  std::string xml = buf.str();
  const std::string site = "<site name=\"flange\"";
  const size_t at = xml.find(site);
  ASSERT_NE(at, std::string::npos);
  xml.insert(at,
             "<body name=\"payload\" pos=\"0 0 0.0785\"><inertial pos=\"0 0 0\" mass=\"3\" "
             "diaginertia=\"1e-4 1e-4 1e-4\"/></body>");
  MjModelPtr loaded = LoadMjcfString(xml);
  const ArmLayout L = ResolveArm(loaded.get(), "er3 + payload");
  NominalDynamics dyn(std::move(loaded), FrictionParams::Zero(6));
  const Eigen::VectorXd bound = GravityBounds(dyn, 9);
  // Values quoted in er3.xml.
  EXPECT_NEAR(bound[0], 0.0, 1e-9);
  EXPECT_NEAR(bound[1], 60.0, 0.05);
  EXPECT_NEAR(bound[2], 20.2, 0.05);
  EXPECT_NEAR(bound[3], 2.62, 0.01);
  EXPECT_NEAR(bound[4], 2.62, 0.01);
  EXPECT_NEAR(bound[5], 0.0, 1e-9);
  for (int j = 0; j < 6; ++j) EXPECT_GE(L.tau_max[j], 2 * bound[j]) << "joint " << j + 1;
}

}  // namespace
}  // namespace armbench::test_er3_model
