// SPDX-License-Identifier: MIT
#include "model/friction.h"

#include "core/error.h"
#include "math/nonlinear.h"

namespace armbench {

void FrictionTorque(const FrictionParams& p, const Eigen::Ref<const Eigen::VectorXd>& qd,
                    Eigen::Ref<Eigen::VectorXd> out) {
  ARMBENCH_DEMAND(qd.size() == p.coulomb.size() && out.size() == qd.size());
  for (Eigen::Index i = 0; i < qd.size(); ++i)  // eq. (2)
    out[i] = p.coulomb[i] * Sgn(qd[i]) + p.viscous[i] * qd[i] + p.offset[i];
}

}  // namespace armbench
