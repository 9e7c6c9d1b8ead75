#include "model/nominal_dynamics.h"

#include "core/error.h"

namespace armbench {

NominalDynamics::NominalDynamics(MjModelPtr model, FrictionParams friction)
    : model_(std::move(model)), data_(mj_makeData(model_.get())), friction_(std::move(friction)) {
  ARMBENCH_DEMAND(model_ && data_);
  n_ = model_->nv;
  ARMBENCH_DEMAND(model_->nq == n_);
  ARMBENCH_DEMAND(friction_.coulomb.size() == n_ && friction_.viscous.size() == n_ &&
                  friction_.offset.size() == n_);
  work_.setZero(n_);
  work2_.setZero(n_);
}

void NominalDynamics::SetState(const Eigen::Ref<const Eigen::VectorXd>& q,
                               const Eigen::Ref<const Eigen::VectorXd>& qd) {
  ARMBENCH_DEMAND(q.size() == n_ && qd.size() == n_);
  mjData* d = data_.get();
  for (int i = 0; i < n_; ++i) {
    d->qpos[i] = q[i];
    d->qvel[i] = qd[i];
  }
  mj_kinematics(model_.get(), d);
  mj_comPos(model_.get(), d);
}

void NominalDynamics::Inertia() {
  mj_crb(model_.get(), data_.get());
  mj_factorM(model_.get(), data_.get());
}

void NominalDynamics::MassMatrix(const Eigen::Ref<const Eigen::VectorXd>& q,
                                 Eigen::Ref<Eigen::MatrixXd> M) {
  ARMBENCH_DEMAND(M.rows() == n_ && M.cols() == n_);
  work_.setZero();
  SetState(q, work_);
  Inertia();
  // mj_fullM writes row-major; M is symmetric so the layout does not matter.
  mj_fullM(model_.get(), M.data(), data_->qM);
}

void NominalDynamics::Bias(const Eigen::Ref<const Eigen::VectorXd>& q,
                           const Eigen::Ref<const Eigen::VectorXd>& qd,
                           Eigen::Ref<Eigen::VectorXd> bias) {
  ARMBENCH_DEMAND(bias.size() == n_);
  SetState(q, qd);
  mj_comVel(model_.get(), data_.get());
  mj_rne(model_.get(), data_.get(), 0, data_->qfrc_bias);
  for (int i = 0; i < n_; ++i) bias[i] = data_->qfrc_bias[i];
}

void NominalDynamics::Gravity(const Eigen::Ref<const Eigen::VectorXd>& q,
                              Eigen::Ref<Eigen::VectorXd> g) {
  work2_.setZero();
  Bias(q, work2_, g);
}

void NominalDynamics::Friction(const Eigen::Ref<const Eigen::VectorXd>& qd,
                               Eigen::Ref<Eigen::VectorXd> f) {
  FrictionTorque(friction_, qd, f);
  for (int i = 0; i < n_; ++i) f[i] += model_->dof_damping[i] * qd[i];
}

void NominalDynamics::FreeAcceleration(const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::VectorXd>& qd,
                                       Eigen::Ref<Eigen::VectorXd> acc, Eigen::MatrixXd* M_out) {
  ARMBENCH_DEMAND(acc.size() == n_);
  SetState(q, qd);
  Inertia();
  mj_comVel(model_.get(), data_.get());
  mj_rne(model_.get(), data_.get(), 0, data_->qfrc_bias);
  Friction(qd, work_);
  for (int i = 0; i < n_; ++i) work_[i] = -(data_->qfrc_bias[i] + work_[i]);
  mj_solveM(model_.get(), data_.get(), acc.data(), work_.data(), 1);  // eq. (A.2)
  if (M_out) {
    ARMBENCH_DEMAND(M_out->rows() == n_ && M_out->cols() == n_);
    mj_fullM(model_.get(), M_out->data(), data_->qM);
  }
}

void NominalDynamics::SolveM(const Eigen::Ref<const Eigen::VectorXd>& y,
                             Eigen::Ref<Eigen::VectorXd> out) {
  ARMBENCH_DEMAND(y.size() == n_ && out.size() == n_);
  work2_ = y;
  mj_solveM(model_.get(), data_.get(), out.data(), work2_.data(), 1);
}

}  // namespace armbench
