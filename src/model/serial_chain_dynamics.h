// SPDX-License-Identifier: MIT
// Rigid-body terms of a serial chain of hinge joints (body i hangs from body i - 1, one hinge
// each, as the ER3 and arm3 MJCFs are), computed by fixed-structure recursions in world
// coordinates instead of MuJoCo's general stages:
//   placement  joint axes z_i and anchors o_i, body COMs c_i and world inertias I_i at q
//              (MuJoCo's conventions: parent frame * (body_pos, body_quat), then the hinge
//              rotation by q_i - qpos0_i about jnt_axis through jnt_pos, then the inertial
//              frame body_ipos, body_iquat);
//   M(q)       composite-rigid-body algorithm: with the subtree's spatial inertia about the
//              world origin Ic_i and the joint's motion axis S_i = [z_i; o_i x z_i],
//              M_ij = M_ji = S_j^T Ic_i S_i (j <= i), plus dof_armature on the diagonal;
//   bias       recursive Newton-Euler at qdd = 0 with the base accelerating at -gravity:
//              C(q, qd) qd + G(q), MuJoCo's qfrc_bias;
//   gravity    G(q), the bias at qd = 0, from the subtrees' masses and first moments alone
//              (no velocity pass, no inertia tensors).
// The same quantities as MuJoCo's mj_crb / mj_rne, computed in another order, so they agree to
// rounding (tests/model/test_serial_chain_dynamics.cc: relative 1e-13 on both arms), not bitwise.
// Everything is sized in the constructor; no query allocates.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <vector>

namespace armbench {

class SerialChainDynamics {
 public:
  // True when `m` is a serial chain of hinges this class computes exactly: nq = nv = njnt =
  // nbody - 1, body i's parent is i - 1, one hinge per body, joint i - 1 on body i, no mocap.
  static bool Applies(const mjModel* m);
  explicit SerialChainDynamics(const mjModel* m);

  int n() const { return n_; }
  // Places the chain at q (n angles).
  void Place(const double* q);
  // M(q) at the last placement, dense row-major n x n, including armature.
  void MassMatrix(double* M);
  // C(q, qd) qd + G(q) at the last placement.
  void Bias(const double* qd, double* bias);
  // G(q) at the last placement: the same as Bias at qd = 0, to rounding.
  void Gravity(double* g);

 private:
  struct Link {  // constant, from the model
    // In the parent's frame: the hinge axis and anchor before the joint turns.
    Eigen::Vector3d axis_in_parent, anchor_in_parent;
    // body_rot, body_rot K and body_rot K^2 (K = [axis]x): body_rot Rot(axis, t) =
    // rot + sin t rot_k + (1 - cos t) rot_k2.
    Eigen::Matrix3d rot, rot_k, rot_k2;
    Eigen::Vector3d anchor, com_from_anchor;  // in the body frame: jnt_pos, ipos - jnt_pos
    Eigen::Matrix3d inertia;  // about the COM, in the body frame (iquat diag iquat^T)
    double mass, qpos0, armature;
  };
  struct Placed {             // at the current q, world frame
    Eigen::Vector3d z, o, c;  // hinge axis, anchor, COM
    Eigen::Matrix3d R;        // body orientation
  };
  int n_;
  Eigen::Vector3d gravity_;
  std::vector<Link> links_;
  std::vector<Placed> placed_;
  // World inertias R I R^T about each COM, computed on first use at a placement: G(q) never
  // needs them.
  void EnsureWorldInertias();
  bool world_inertias_ = false;
  std::vector<Eigen::Matrix3d> world_inertia_;
  // Newton-Euler scratch: each link's force and moment about its COM.
  std::vector<Eigen::Vector3d> force_, moment_;
  // Composite-rigid-body scratch: u_i = o_i x z_i, the linear part of the motion axis.
  std::vector<Eigen::Vector3d> u_;
};

}  // namespace armbench
