#include "model/rigid_body_evaluator.h"

#include <cstring>

#include "core/error.h"
#include "model/model_cache.h"

namespace armbench {
namespace {

std::shared_ptr<const mjModel> DynamicsOnly(MjModelPtr m) {
  ARMBENCH_DEMAND(m);
  StripToDynamics(m.get());
  return std::shared_ptr<const mjModel>(std::move(m));
}

bool SameState(const double* a, const double* b, int n) {
  return std::memcmp(a, b, sizeof(double) * n) == 0;
}

bool AllZero(const double* v, int n) {
  for (int i = 0; i < n; ++i)
    if (v[i] != 0.0) return false;
  return true;
}

}  // namespace

RigidBodyEvaluator::RigidBodyEvaluator(MjModelPtr model)
    : RigidBodyEvaluator(DynamicsOnly(std::move(model))) {}

RigidBodyEvaluator::RigidBodyEvaluator(std::shared_ptr<const mjModel> dynamics_only_model)
    : model_(std::move(dynamics_only_model)) {
  ARMBENCH_DEMAND(model_ && model_->ngeom == 0 && model_->nsite == 0);
  data_.reset(mj_makeData(model_.get()));
  ARMBENCH_DEMAND(data_);
  n_ = model_->nv;
  ARMBENCH_DEMAND(model_->nq == n_);
}

bool RigidBodyEvaluator::AtPosition(const double* q) {
  mjData* d = data_.get();
  if (position_ && SameState(q, d->qpos, n_)) return false;
  std::memcpy(d->qpos, q, sizeof(double) * n_);
  mj_kinematics(model_.get(), d);
  mj_comPos(model_.get(), d);
  ++counts_.positions;
  position_ = true;
  inertia_ = factor_ = velocity_ = bias_ = false;
  return true;
}

bool RigidBodyEvaluator::EnsureInertia() {
  ARMBENCH_DEMAND(position_);
  if (inertia_) return false;
  mj_crb(model_.get(), data_.get());
  ++counts_.inertias;
  inertia_ = true;
  return true;
}

bool RigidBodyEvaluator::EnsureFactor() {
  EnsureInertia();
  if (factor_) return false;
  mj_factorM(model_.get(), data_.get());
  ++counts_.factorisations;
  factor_ = true;
  return true;
}

bool RigidBodyEvaluator::AtVelocity(const double* qd) {
  ARMBENCH_DEMAND(position_);
  mjData* d = data_.get();
  if (velocity_ && SameState(qd, d->qvel, n_)) return false;
  std::memcpy(d->qvel, qd, sizeof(double) * n_);
  if (AllZero(qd, n_)) {
    // At rest (G(q) = the bias at zero velocity) every body's spatial velocity is zero and so
    // is cdof_dot = cvel x cdof: mj_comVel would compute exactly these zeros (its products with
    // a zero velocity change no later sum in mj_rne; tests/test_nominal_dynamics.cc compares
    // the bias bitwise), so they are written instead of computed.
    mju_zero(d->cvel, 6 * model_->nbody);
    mju_zero(d->cdof_dot, 6 * model_->nv);
  } else {
    mj_comVel(model_.get(), d);
  }
  ++counts_.velocities;
  velocity_ = true;
  bias_ = false;
  return true;
}

bool RigidBodyEvaluator::EnsureBias() {
  ARMBENCH_DEMAND(velocity_);
  if (bias_) return false;
  mj_rne(model_.get(), data_.get(), 0, data_->qfrc_bias);
  ++counts_.biases;
  bias_ = true;
  return true;
}

void RigidBodyEvaluator::SolveM(const double* y, double* x) {
  ARMBENCH_DEMAND(factor_);
  mj_solveM(model_.get(), data_.get(), x, y, 1);
}

}  // namespace armbench
