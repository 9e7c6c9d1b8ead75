// SPDX-License-Identifier: MIT
// Velocity from measured angles as a drive without a tachometer computes it: the finite
// difference through a first-order low-pass ("dirty derivative"), discretised by backward Euler:
//   v_k = v_{k-1} + beta ((q_k - q_{k-1}) / dt - v_{k-1}),  beta = dt w / (1 + dt w),
//   w = 2 pi cutoff_hz.
// Used by the PD+ controller and the momentum observer. Update() allocates nothing.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace armbench {

class FilteredDifference {
 public:
  FilteredDifference(int n, double dt, double cutoff_hz)
      : dt_(dt), beta_(dt * 2.0 * M_PI * cutoff_hz / (1.0 + dt * 2.0 * M_PI * cutoff_hz)) {
    q_prev_.setZero(n);
    v_.setZero(n);
  }
  // Starts from q0 at rest.
  void Reset(const Eigen::VectorXd& q0) {
    q_prev_ = q0;
    v_.setZero();
  }
  const Eigen::VectorXd& Update(const Eigen::VectorXd& q) {
    for (Eigen::Index i = 0; i < q.size(); ++i)
      v_[i] += beta_ * ((q[i] - q_prev_[i]) / dt_ - v_[i]);
    q_prev_ = q;
    return v_;
  }
  const Eigen::VectorXd& velocity() const { return v_; }

 private:
  double dt_, beta_;
  Eigen::VectorXd q_prev_, v_;
};

}  // namespace armbench
