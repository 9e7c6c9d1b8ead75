// SPDX-License-Identifier: MIT
// A constant setpoint given as a fraction of each joint's range: q_d = centre + fraction x
// half-range (model/arm_envelope.h), so the controller study's regulation task fits any arm.
#include <cstdio>

#include "core/error.h"
#include "references/setpoint.h"

namespace armbench {
namespace {

std::vector<ParamSpec> RangeSetpointParams() {
  return {{"fraction", ParamKind::kVector, nullptr, ParamRule::kAny,
           "q_d = centre of the joint's range + this x its half-range (an unlimited joint: 0 and "
           "pi), each in [-1, 1] (required)"}};
}

std::unique_ptr<Reference> MakeRangeSetpoint(const ReferenceSetup& setup, const ParamValues& p) {
  const Eigen::VectorXd& f = p.Vector("fraction");
  for (int j = 0; j < f.size(); ++j)
    if (!(f[j] >= -1 && f[j] <= 1)) {
      char buf[160];
      std::snprintf(buf, sizeof(buf),
                    "reference.fraction[%d]: expected a fraction of the half-range in [-1, 1], "
                    "got %.6g",
                    j, f[j]);
      throw InputError(buf);
    }
  return MakeSetpoint(setup.arm.centre + f.cwiseProduct(setup.arm.half_range));
}

}  // namespace

const ReferenceInfo& SetpointInfo();
const ReferenceInfo& RangeSetpointInfo();

bool IsSetpointKind(const std::string& kind) {
  return kind == SetpointInfo().name || kind == RangeSetpointInfo().name;
}

const ReferenceInfo& RangeSetpointInfo() {
  static const ReferenceInfo info{
      "range_setpoint", "constant joint setpoint given as fractions of each joint's range",
      &RangeSetpointParams, &MakeRangeSetpoint};
  return info;
}

}  // namespace armbench
