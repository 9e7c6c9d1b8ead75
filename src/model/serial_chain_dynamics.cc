// SPDX-License-Identifier: MIT
#include "model/serial_chain_dynamics.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/error.h"

namespace armbench {

bool SerialChainDynamics::Applies(const mjModel* m) {
  const int n = m->nv;
  if (n < 1 || m->nq != n || m->njnt != n || m->nbody != n + 1) return false;
  for (int i = 1; i < m->nbody; ++i) {
    const int j = i - 1;
    if (m->body_parentid[i] != i - 1 || m->body_jntnum[i] != 1 || m->body_jntadr[i] != j ||
        m->jnt_type[j] != mjJNT_HINGE || m->jnt_qposadr[j] != j || m->jnt_dofadr[j] != j ||
        m->body_mocapid[i] >= 0)
      return false;
  }
  return true;
}

SerialChainDynamics::SerialChainDynamics(const mjModel* m) : n_(m->nv) {
  ARMBENCH_DEMAND(Applies(m));
  gravity_ = (m->opt.disableflags & mjDSBL_GRAVITY)
                 ? Eigen::Vector3d::Zero()
                 : Eigen::Vector3d(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
  auto quat = [](const mjtNum* q) {
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  };
  auto vec = [](const mjtNum* v) { return Eigen::Vector3d(v[0], v[1], v[2]); };
  for (int i = 1; i < m->nbody; ++i) {
    const int j = i - 1;
    Link l;
    const Eigen::Matrix3d body_rot = quat(m->body_quat + 4 * i);
    const Eigen::Vector3d axis = vec(m->jnt_axis + 3 * j).normalized();
    l.anchor = vec(m->jnt_pos + 3 * j);
    l.axis_in_parent = body_rot * axis;
    l.anchor_in_parent = vec(m->body_pos + 3 * i) + body_rot * l.anchor;
    // Rodrigues: rotation by t about the axis = E + sin t K + (1 - cos t) K^2, K = [axis]x.
    Eigen::Matrix3d K;
    K << 0, -axis.z(), axis.y(), axis.z(), 0, -axis.x(), -axis.y(), axis.x(), 0;
    l.rot = body_rot;
    l.rot_k = body_rot * K;
    l.rot_k2 = body_rot * K * K;
    l.com_from_anchor = vec(m->body_ipos + 3 * i) - l.anchor;
    const Eigen::Matrix3d R = quat(m->body_iquat + 4 * i);
    l.inertia = R * vec(m->body_inertia + 3 * i).asDiagonal() * R.transpose();
    l.mass = m->body_mass[i];
    l.qpos0 = m->qpos0[j];
    l.armature = m->dof_armature[j];
    links_.push_back(l);
  }
  placed_.resize(n_);
  world_inertia_.resize(n_);
  force_.resize(n_);
  moment_.resize(n_);
  u_.resize(n_);
}

void SerialChainDynamics::Place(const double* q) {
  // MuJoCo's placement (mj_kinematics): body i's frame is its parent's frame moved by
  // (body_pos, body_quat), then turned by q_i - qpos0_i about the hinge axis through the
  // anchor jnt_pos. With the constant parts folded into Link: the anchor o_i and axis z_i from
  // the parent's frame (R, p), the body's rotation R_i = R body_rot Rot(axis, t), its origin
  // o_i - R_i anchor and its COM o_i + R_i (ipos - anchor).
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // parent's frame (the world first)
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int i = 0; i < n_; ++i) {
    const Link& l = links_[i];
    Placed& x = placed_[i];
    x.z = R * l.axis_in_parent;
    x.o = p + R * l.anchor_in_parent;
    const double t = q[i] - l.qpos0;
    const double s = std::sin(t), versine = 1.0 - std::cos(t);
    R = R * (l.rot + s * l.rot_k + versine * l.rot_k2);
    p = x.o - R * l.anchor;
    x.c = x.o + R * l.com_from_anchor;
    x.R = R;
  }
  world_inertias_ = false;
}

void SerialChainDynamics::EnsureWorldInertias() {
  if (world_inertias_) return;
  for (int i = 0; i < n_; ++i)
    world_inertia_[i] = placed_[i].R * links_[i].inertia * placed_[i].R.transpose();
  world_inertias_ = true;
}

void SerialChainDynamics::MassMatrix(double* M) {
  EnsureWorldInertias();
  for (int i = 0; i < n_; ++i) u_[i] = placed_[i].o.cross(placed_[i].z);
  // Composite spatial inertia of links i..n-1 about the world origin:
  //   Ic = [J, S(h); -S(h), m E],  J = sum I_k + m_k (|c_k|^2 E - c_k c_k^T),  h = sum m_k c_k.
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  double mass = 0;
  for (int i = n_ - 1; i >= 0; --i) {
    const Placed& x = placed_[i];
    const double m = links_[i].mass;
    J += world_inertia_[i] +
         m * (x.c.squaredNorm() * Eigen::Matrix3d::Identity() - x.c * x.c.transpose());
    h += m * x.c;
    mass += m;
    // Ic S_i as a force [moment; force].
    const Eigen::Vector3d moment = J * x.z + h.cross(u_[i]);
    const Eigen::Vector3d force = mass * u_[i] - h.cross(x.z);
    for (int j = 0; j <= i; ++j) {
      const double mij = placed_[j].z.dot(moment) + u_[j].dot(force);
      M[i * n_ + j] = M[j * n_ + i] = mij;
    }
    M[i * n_ + i] += links_[i].armature;
  }
}

void SerialChainDynamics::Bias(const double* qd, double* bias) {
  EnsureWorldInertias();
  // Forward: angular velocity w, angular acceleration wd and the acceleration a of the joint
  // anchor, the base accelerating at -gravity (so the forces include G); qdd = 0.
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), wd = Eigen::Vector3d::Zero(), a = -gravity_;
  Eigen::Vector3d o = placed_[0].o;
  for (int i = 0; i < n_; ++i) {
    const Placed& x = placed_[i];
    const Eigen::Vector3d r = x.o - o;
    a += wd.cross(r) + w.cross(w.cross(r));  // anchor i, a point of the parent
    const Eigen::Vector3d wz = x.z * qd[i];
    wd += w.cross(wz);
    w += wz;
    o = x.o;
    const Eigen::Vector3d rc = x.c - x.o;
    const Eigen::Vector3d ac = a + wd.cross(rc) + w.cross(w.cross(rc));
    force_[i] = links_[i].mass * ac;
    moment_[i] = world_inertia_[i] * wd + w.cross(world_inertia_[i] * w);
  }
  // Backward: force f and moment t about anchor i of links i..n-1; bias_i = z_i . t.
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), t = Eigen::Vector3d::Zero();
  for (int i = n_ - 1; i >= 0; --i) {
    const Placed& x = placed_[i];
    if (i + 1 < n_) t += (placed_[i + 1].o - x.o).cross(f);  // the child's, moved to o_i
    t += moment_[i] + (x.c - x.o).cross(force_[i]);
    f += force_[i];
    bias[i] = x.z.dot(t);
  }
}

void SerialChainDynamics::Gravity(double* g) {
  // At qd = 0 (and qdd = 0) every link is at rest: its only force is -m_k gravity at its COM,
  // and the moment about anchor o_i of links i..n-1 is
  //   sum_k (c_k - o_i) x (-m_k gravity) = (h_i - m_i o_i) x (-gravity),
  // with h_i = sum_k m_k c_k and m_i = sum_k m_k over k >= i. G_i = z_i . that moment.
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  double mass = 0;
  for (int i = n_ - 1; i >= 0; --i) {
    const Placed& x = placed_[i];
    h += links_[i].mass * x.c;
    mass += links_[i].mass;
    g[i] = x.z.dot((h - mass * x.o).cross(-gravity_));
  }
}

}  // namespace armbench
