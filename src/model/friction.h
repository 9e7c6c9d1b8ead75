// SPDX-License-Identifier: MIT
// Joint friction of the observer paper, eq. (2): f(qd) = f_c sgn(qd) + f_v qd + f_b,
// per joint, with sgn(0) = 0.
#pragma once

#include <Eigen/Core>

namespace armbench {

struct FrictionParams {
  Eigen::VectorXd coulomb;  // f_c [N m]
  Eigen::VectorXd viscous;  // f_v [N m s/rad]
  Eigen::VectorXd offset;   // f_b [N m]

  static FrictionParams Zero(int n) {
    return {Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  }
  FrictionParams Scaled(double s) const { return {coulomb * s, viscous * s, offset * s}; }
};

// out = f(qd), eq. (2). Sizes must match params.
void FrictionTorque(const FrictionParams& p, const Eigen::Ref<const Eigen::VectorXd>& qd,
                    Eigen::Ref<Eigen::VectorXd> out);

}  // namespace armbench
