// SPDX-License-Identifier: MIT
#include "model/arm_envelope.h"

#include <algorithm>

#include "math/constants.h"

namespace armbench {

ArmEnvelope RangeEnvelope(const mjModel* m, const ArmLayout& layout) {
  ArmEnvelope env{Eigen::VectorXd::Zero(layout.n), Eigen::VectorXd::Constant(layout.n, kPi),
                  layout.tau_max};
  for (int j = 0; j < layout.n; ++j) {
    if (!m->jnt_limited[j]) continue;
    const double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
    env.centre[j] = 0.5 * (lo + hi);
    env.half_range[j] = std::min(0.5 * (hi - lo), kPi);
  }
  return env;
}

ArmEnvelope EnvelopeAroundHome(const mjModel* m, const ArmLayout& layout, double excursion) {
  ArmEnvelope env = RangeEnvelope(m, layout);
  const int home = mj_name2id(m, mjOBJ_KEY, "home");
  if (home < 0) return env;
  for (int j = 0; j < layout.n; ++j) {
    if (!m->jnt_limited[j]) continue;
    const double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
    const double q = m->key_qpos[home * m->nq + m->jnt_qposadr[j]];
    if (q - excursion * env.half_range[j] > lo && q + excursion * env.half_range[j] < hi)
      env.centre[j] = q;
  }
  return env;
}

}  // namespace armbench
