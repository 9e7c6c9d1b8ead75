// SPDX-License-Identifier: MIT
#include "controllers/controller.h"

#include "core/error.h"

namespace armbench {

const Eigen::VectorXd& Controller::Signal(int) const {
  ARMBENCH_DEMAND(false && "Signal() called on a controller that declares no signals");
  static const Eigen::VectorXd kEmpty;
  return kEmpty;
}

}  // namespace armbench
