// SPDX-License-Identifier: MIT
// The constant setpoint of references/setpoint.cc, for kinds that compute q_d
// (references/range_setpoint.cc).
#pragma once

#include "references/reference.h"

namespace armbench {

std::unique_ptr<Reference> MakeSetpoint(Eigen::VectorXd q);

// True for the kinds that make a constant setpoint (Reference::IsSetpoint), known before the
// model is: the controller study checks a scenario's shape with it.
bool IsSetpointKind(const std::string& kind);

}  // namespace armbench
