// SPDX-License-Identifier: MIT
#include "math/synchronization.h"

#include "core/error.h"

namespace armbench {
namespace {

// Cyclic neighbours of axis i (0-based): i-1 and i+1 wrap around, as the text under eq. (11)
// says ("for i = 1 let i-1 = n; for i = n let i+1 = 1").
int Prev(int i, int n) { return (i + n - 1) % n; }
int Next(int i, int n) { return (i + 1) % n; }

// Left side of eq. (23) without kappa_g: kp_i + kd_i + (1 + 2 lambda) ke_i + lambda ke_{i-1}
// + lambda ke_{i+1}.
Eigen::VectorXd GainSum(const Eigen::VectorXd& kp, const Eigen::VectorXd& kd,
                        const Eigen::VectorXd& ke, double lambda) {
  const int n = static_cast<int>(kp.size());
  ARMBENCH_DEMAND(n >= 1 && kd.size() == n && ke.size() == n);
  ARMBENCH_DEMAND(n >= 2 || ke.isZero());
  Eigen::VectorXd s(n);
  for (int i = 0; i < n; ++i)
    s[i] = kp[i] + kd[i] + (1.0 + 2.0 * lambda) * ke[i] + lambda * ke[Prev(i, n)] +
           lambda * ke[Next(i, n)];
  return s;
}

}  // namespace

Eigen::MatrixXd SynchronizationMatrix(int n) {
  ARMBENCH_DEMAND(n >= 2);
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(n, n);
  // Eq. (11) row i: +2 on the diagonal, -1 for each neighbour. Accumulating (-=) rather than
  // assigning makes n = 2 come out literally as E_1 = 2 e_1 - e_2 - e_2.
  for (int i = 0; i < n; ++i) {
    T(i, i) += 2.0;
    T(i, Prev(i, n)) -= 1.0;
    T(i, Next(i, n)) -= 1.0;
  }
  return T;
}

Eigen::VectorXd TorqueBound(const Eigen::VectorXd& kappa_g, const Eigen::VectorXd& kp,
                            const Eigen::VectorXd& kd, const Eigen::VectorXd& ke, double lambda) {
  ARMBENCH_DEMAND(kappa_g.size() == kp.size());
  return kappa_g + GainSum(kp, kd, ke, lambda);  // eq. (22)
}

bool GainConditionHolds(const Eigen::VectorXd& kappa_g, const Eigen::VectorXd& kp,
                        const Eigen::VectorXd& kd, const Eigen::VectorXd& ke, double lambda,
                        const Eigen::VectorXd& tau_max) {
  ARMBENCH_DEMAND(kappa_g.size() == kp.size() && tau_max.size() == kp.size());
  const Eigen::VectorXd lhs = GainSum(kp, kd, ke, lambda);
  for (Eigen::Index i = 0; i < lhs.size(); ++i)
    if (!(lhs[i] <= tau_max[i] - kappa_g[i])) return false;  // eq. (23)
  return true;
}

}  // namespace armbench
