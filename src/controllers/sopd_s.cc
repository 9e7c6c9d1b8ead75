// SPDX-License-Identifier: MIT
// SOPD+S (Zhu 2014; controller paper eq. (44)): tanh-saturated PD+ with synchronization and
// the linear filter of eq. (41):
//   tau = g(q) - Kp Tanh(e) - Kd Tanh(v) - (I + lambda T)^T Ke Tanh(eps),
//   v = q_c + B q,  q_c' = -A (q_c + B q)   (eq. (41), v' = -A v + B q').
#include "controllers/output_feedback_pd.h"

namespace armbench {
namespace {

std::vector<ParamSpec> SopdSParams() {
  using namespace ofpd_params;
  return {Kp(), Kd(), Ke(), FilterA(), FilterB(), Lambda()};
}

std::unique_ptr<Controller> MakeSopdS(PluginSetup setup, const ParamValues& p) {
  OutputFeedbackPdLaw law = GainsFromParams(p, /*synchronized=*/true);
  law.feedback = {Shape::kTanh, 1.0};
  law.filter = {Shape::kIdentity, 1.0};  // "the filter is the same as eq. (41)"
  return std::make_unique<OutputFeedbackPd>(std::move(setup), std::move(law));
}

}  // namespace

const ControllerInfo& SopdSInfo() {
  static const ControllerInfo info{
      "sopd_s", "SOPD+S: tanh-saturated output-feedback PD+ with synchronization, eq. (44)",
      &SopdSParams, &MakeSopdS};
  return info;
}

}  // namespace armbench
