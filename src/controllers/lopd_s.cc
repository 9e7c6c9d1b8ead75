// SPDX-License-Identifier: MIT
// LOPD+S (controller paper Remark 7, eq. (40)-(41)): the linear, unsaturated counterpart,
//   tau = g(q) - Kp e - Kd v - (I + lambda T)^T Ke eps,   v' = -A v + B q'.
// With v = q_c + B q the filter (41) is q_c' = -A (q_c + B q), the same structure as eq. (18)
// with Phi = identity. Its torque has no a-priori bound.
#include "controllers/output_feedback_pd.h"

namespace armbench {
namespace {

std::vector<ParamSpec> LopdSParams() {
  using namespace ofpd_params;
  return {Kp(), Kd(), Ke(), FilterA(), FilterB(), Lambda()};
}

std::unique_ptr<Controller> MakeLopdS(PluginSetup setup, const ParamValues& p) {
  OutputFeedbackPdLaw law = GainsFromParams(p, /*synchronized=*/true);
  law.feedback = {Shape::kIdentity, 1.0};
  law.filter = {Shape::kIdentity, 1.0};
  return std::make_unique<OutputFeedbackPd>(std::move(setup), std::move(law));
}

}  // namespace

const ControllerInfo& LopdSInfo() {
  static const ControllerInfo info{
      "lopd_s", "LOPD+S: linear output-feedback PD+ with synchronization, eq. (40)-(41)",
      &LopdSParams, &MakeLopdS};
  return info;
}

}  // namespace armbench
