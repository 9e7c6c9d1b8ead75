// SPDX-License-Identifier: MIT
#include "model/rigid_body_evaluator.h"

#include <cmath>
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

// Dense Cholesky M = L L^T of a symmetric positive definite row-major n x n matrix; L (lower,
// row-major) in `l`. n is a handful of joints, so the textbook loops are the fast ones.
void CholeskyFactor(const double* M, int n, double* l) {
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j <= i; ++j) {
      double s = M[i * n + j];
      for (int k = 0; k < j; ++k) s -= l[i * n + k] * l[j * n + k];
      if (i == j) {
        // M of a physical model is positive definite; a NaN (from a non-finite state) passes
        // on to the run's divergence checks instead of aborting.
        ARMBENCH_DEMAND(!(s <= 0));
        l[i * n + i] = std::sqrt(s);
      } else {
        l[i * n + j] = s / l[j * n + j];
      }
    }
  }
}

// x = M^-1 y = L^-T L^-1 y.
void CholeskySolve(const double* l, int n, const double* y, double* x) {
  for (int i = 0; i < n; ++i) {
    double s = y[i];
    for (int k = 0; k < i; ++k) s -= l[i * n + k] * x[k];
    x[i] = s / l[i * n + i];
  }
  for (int i = n - 1; i >= 0; --i) {
    double s = x[i];
    for (int k = i + 1; k < n; ++k) s -= l[k * n + i] * x[k];
    x[i] = s / l[i * n + i];
  }
}

}  // namespace

RigidBodyEvaluator::RigidBodyEvaluator(MjModelPtr model)
    : RigidBodyEvaluator(DynamicsOnly(std::move(model))) {}

RigidBodyBackend PreferredBackend(const mjModel* model) {
  return SerialChainDynamics::Applies(model) ? RigidBodyBackend::kSerialChain
                                             : RigidBodyBackend::kMujoco;
}

RigidBodyEvaluator::RigidBodyEvaluator(std::shared_ptr<const mjModel> dynamics_only_model,
                                       RigidBodyBackend backend)
    : model_(std::move(dynamics_only_model)) {
  ARMBENCH_DEMAND(model_ && model_->ngeom == 0 && model_->nsite == 0);
  data_.reset(mj_makeData(model_.get()));
  ARMBENCH_DEMAND(data_);
  n_ = model_->nv;
  ARMBENCH_DEMAND(model_->nq == n_);
  if (backend == RigidBodyBackend::kSerialChain) {
    chain_ = std::make_unique<SerialChainDynamics>(model_.get());
    chain_m_.assign(static_cast<size_t>(n_) * n_, 0.0);
    cholesky_.assign(static_cast<size_t>(n_) * n_, 0.0);
    chain_bias_.assign(n_, 0.0);
  }
}

bool RigidBodyEvaluator::AtPosition(const double* q) {
  mjData* d = data_.get();
  if (position_ && SameState(q, d->qpos, n_)) return false;
  std::memcpy(d->qpos, q, sizeof(double) * n_);
  if (chain_) {
    chain_->Place(q);
  } else {
    mj_kinematics(model_.get(), d);
    mj_comPos(model_.get(), d);
  }
  ++counts_.positions;
  position_ = true;
  inertia_ = factor_ = velocity_ = bias_ = false;
  return true;
}

bool RigidBodyEvaluator::EnsureInertia() {
  ARMBENCH_DEMAND(position_);
  if (inertia_) return false;
  if (chain_) {
    chain_->MassMatrix(chain_m_.data());
  } else {
    mj_crb(model_.get(), data_.get());
  }
  ++counts_.inertias;
  inertia_ = true;
  return true;
}

bool RigidBodyEvaluator::EnsureFactor() {
  EnsureInertia();
  if (factor_) return false;
  if (chain_)
    CholeskyFactor(chain_m_.data(), n_, cholesky_.data());
  else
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
  if (chain_) {
    // The Newton-Euler pass of EnsureBias uses qd directly: nothing to precompute.
  } else if (AllZero(qd, n_)) {
    // At rest (G(q) = the bias at zero velocity) every body's spatial velocity is zero and so
    // is cdof_dot = cvel x cdof: mj_comVel would compute exactly these zeros (its products with
    // a zero velocity change no later sum in mj_rne; tests/runner/test_nominal_dynamics.cc compares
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
  if (chain_ && AllZero(data_->qvel, n_))
    chain_->Gravity(chain_bias_.data());  // G(q): no velocity terms to propagate
  else if (chain_)
    chain_->Bias(data_->qvel, chain_bias_.data());
  else
    mj_rne(model_.get(), data_.get(), 0, data_->qfrc_bias);
  ++counts_.biases;
  bias_ = true;
  return true;
}

void RigidBodyEvaluator::CopyM(double* M) const {
  ARMBENCH_DEMAND(inertia_);
  if (chain_)
    std::memcpy(M, chain_m_.data(), sizeof(double) * n_ * n_);
  else
    mj_fullM(model_.get(), M, data_->qM);
}

void RigidBodyEvaluator::SolveM(const double* y, double* x) {
  ARMBENCH_DEMAND(factor_);
  if (chain_)
    CholeskySolve(cholesky_.data(), n_, y, x);
  else
    mj_solveM(model_.get(), data_.get(), x, y, 1);
}

}  // namespace armbench
