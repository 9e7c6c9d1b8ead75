// SPDX-License-Identifier: MIT
#include "model/nominal_dynamics.h"

#include "core/error.h"

namespace armbench {

NominalDynamics::NominalDynamics(MjModelPtr model, FrictionParams friction)
    : NominalDynamics(std::make_shared<RigidBodyEvaluator>(std::move(model)), std::move(friction)) {
}

NominalDynamics::NominalDynamics(std::shared_ptr<RigidBodyEvaluator> rigid_body,
                                 FrictionParams friction)
    : rigid_body_(std::move(rigid_body)), friction_(std::move(friction)) {
  ARMBENCH_DEMAND(rigid_body_);
  n_ = rigid_body_->n();
  ARMBENCH_DEMAND(friction_.coulomb.size() == n_ && friction_.viscous.size() == n_ &&
                  friction_.offset.size() == n_);
  zero_.setZero(n_);
  work_.setZero(n_);
}

void NominalDynamics::AtPosition(const Eigen::Ref<const Eigen::VectorXd>& q) {
  ARMBENCH_DEMAND(q.size() == n_);
  if (rigid_body_->AtPosition(q.data())) ++counts_.positions;
}

void NominalDynamics::AtVelocity(const Eigen::Ref<const Eigen::VectorXd>& qd) {
  ARMBENCH_DEMAND(qd.size() == n_);
  if (rigid_body_->AtVelocity(qd.data())) ++counts_.velocities;
}

void NominalDynamics::EnsureInertia() {
  if (rigid_body_->EnsureInertia()) ++counts_.inertias;
}

void NominalDynamics::EnsureFactor() {
  EnsureInertia();
  if (rigid_body_->EnsureFactor()) ++counts_.factorisations;
}

void NominalDynamics::EnsureBias() {
  if (rigid_body_->EnsureBias()) ++counts_.biases;
}

void NominalDynamics::MassMatrix(const Eigen::Ref<const Eigen::VectorXd>& q,
                                 Eigen::Ref<Eigen::MatrixXd> M) {
  ARMBENCH_DEMAND(M.rows() == n_ && M.cols() == n_);
  AtPosition(q);
  EnsureInertia();
  // CopyM writes row-major; M is symmetric so the layout does not matter.
  rigid_body_->CopyM(M.data());
}

void NominalDynamics::SolveMass(const Eigen::Ref<const Eigen::VectorXd>& q,
                                const Eigen::Ref<const Eigen::VectorXd>& y,
                                Eigen::Ref<Eigen::VectorXd> x) {
  ARMBENCH_DEMAND(y.size() == n_ && x.size() == n_);
  AtPosition(q);
  EnsureFactor();
  for (int i = 0; i < n_; ++i) work_[i] = y[i];  // y and x may be the same array
  rigid_body_->SolveM(work_.data(), x.data());
}

void NominalDynamics::Bias(const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& qd,
                           Eigen::Ref<Eigen::VectorXd> bias) {
  ARMBENCH_DEMAND(bias.size() == n_);
  AtPosition(q);
  AtVelocity(qd);
  EnsureBias();
  const double* b = rigid_body_->bias();
  for (int i = 0; i < n_; ++i) bias[i] = b[i];
}

void NominalDynamics::Gravity(const Eigen::Ref<const Eigen::VectorXd>& q,
                              Eigen::Ref<Eigen::VectorXd> g) {
  Bias(q, zero_, g);
}

void NominalDynamics::Friction(const Eigen::Ref<const Eigen::VectorXd>& qd,
                               Eigen::Ref<Eigen::VectorXd> f) {
  FrictionTorque(friction_, qd, f);
  const double* damping = model()->dof_damping;
  for (int i = 0; i < n_; ++i) f[i] += damping[i] * qd[i];
}

void NominalDynamics::FreeAcceleration(const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       Eigen::Ref<Eigen::VectorXd> acc, Eigen::MatrixXd* M_out) {
  ARMBENCH_DEMAND(acc.size() == n_);
  AtPosition(q);
  EnsureFactor();
  AtVelocity(qd);
  EnsureBias();
  const double* b = rigid_body_->bias();
  Friction(qd, work_);
  for (int i = 0; i < n_; ++i) work_[i] = -(b[i] + work_[i]);
  rigid_body_->SolveM(work_.data(), acc.data());  // eq. (A.2)
  if (M_out) {
    ARMBENCH_DEMAND(M_out->rows() == n_ && M_out->cols() == n_);
    rigid_body_->CopyM(M_out->data());
  }
}

}  // namespace armbench
