// SPDX-License-Identifier: MIT
// Cross-coupled synchronization of the controller paper (Wang, Ji, Zhai 2023): the cyclic
// synchronization matrix T of eq. (11) and the a-priori torque bound of SOFPD+S, eq. (21)-(23).
#pragma once

#include <Eigen/Core>

namespace armbench {

// Eq. (11): E = T e, E_i = 2 e_i - e_{i-1} - e_{i+1} with cyclic neighbours (axis 1's
// neighbours are 2 and n, axis n's are n-1 and 1). Symmetric, positive semidefinite, rows sum
// to zero. Needs n >= 2. For n = 2 both neighbours of each axis are the other axis; the formula
// is applied literally (E_1 = 2 e_1 - e_2 - e_2), giving T = [[2, -2], [-2, 2]].
Eigen::MatrixXd SynchronizationMatrix(int n);

// Eq. (22) (with Lemma 3, eq. (21)): per-joint upper bound of |tau_i| of SOFPD+S,
//   kappa_g_i + kp_i + kd_i + (1 + 2 lambda) ke_i + lambda ke_{i-1} + lambda ke_{i+1},
// cyclic indices as in eq. (11) (so for n = 2 the last two terms are both lambda ke_other,
// matching T above). It holds for every saturating shape bounded by 1 (Sat^a, Tanh), i.e. for
// SOFPD+S, SOFPD+ (ke = 0), SOPD+S and SOPD+ (ke = 0). n = 1 is allowed only with ke = 0
// (no synchronization term).
Eigen::VectorXd TorqueBound(const Eigen::VectorXd& kappa_g, const Eigen::VectorXd& kp,
                            const Eigen::VectorXd& kd, const Eigen::VectorXd& ke, double lambda);

// Gain condition (23): kp_i + kd_i + (1 + 2 lambda) ke_i + lambda ke_{i-1} + lambda ke_{i+1}
// <= tau_max_i - kappa_g_i for every joint. When it holds, eq. (22) keeps |tau_i| <= tau_max_i
// (constraint (9)) without any clipping.
bool GainConditionHolds(const Eigen::VectorXd& kappa_g, const Eigen::VectorXd& kp,
                        const Eigen::VectorXd& kd, const Eigen::VectorXd& ke, double lambda,
                        const Eigen::VectorXd& tau_max);

}  // namespace armbench
