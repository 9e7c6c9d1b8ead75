// SPDX-License-Identifier: MIT
// Gravity bounds of a revolute arm, controller paper Property 3, eq. (8):
//   kappa_gi = sup_q |g_i(q)|,
// the numbers the saturated controllers' gain condition (23) needs.
#pragma once

#include <Eigen/Core>

#include "model/nominal_dynamics.h"

namespace armbench {

// Per-joint max |G_i(q)| of dyn's model. Because every joint is a hinge, G is 2 pi-periodic in
// each q_j, so the sup over R^n is the max over [-pi, pi)^n. Method: a grid of
// samples_per_joint points per joint over [-pi, pi) (all combinations), then, for each joint
// i, a compass (pattern) search for max |G_i| started from the grid's best point, shrinking the
// step from the grid spacing down to 1e-9 rad. For smooth G whose global max lies in the basin
// of the best grid point this gives |G_i|max to far better than 1e-6 N m (the value error is
// quadratic in the final step).
//
// Cost: samples_per_joint^n gravity evaluations (mj_kinematics + mj_comPos + mj_comVel +
// mj_rne each, about a microsecond for a 3-link arm) plus a few hundred per joint for the
// refinement. n = 3 with 73 samples is 389017 evaluations (well under a second); n = 6 needs a
// coarse grid (e.g. 9 samples: 531441 evaluations), which is enough when the peaks are broad
// (they are for gravity, a sum of sinusoids of joint angles). samples_per_joint >= 2, and
// samples_per_joint^n must not exceed 1e9.
Eigen::VectorXd GravityBounds(NominalDynamics& dyn, int samples_per_joint);

}  // namespace armbench
