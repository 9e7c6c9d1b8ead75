// SPDX-License-Identifier: MIT
// SOPD+ of Loria, Kelly, Ortega, Santibanez 1997 (controller paper eq. (42)-(43)):
//   tau = g(q) - Kp Tanh(e) - Kd Tanh(q_c + B q),   q_c' = -A Tanh(q_c + B q).
// No synchronization term. Section 4 uses the SOFPD+S gains without a1, a2, lambda, Ke.
#include "controllers/output_feedback_pd.h"

namespace armbench {
namespace {

std::vector<ParamSpec> SopdParams() {
  using namespace ofpd_params;
  return {Kp(), Kd(), FilterA(), FilterB()};
}

std::unique_ptr<Controller> MakeSopd(PluginSetup setup, const ParamValues& p) {
  OutputFeedbackPdLaw law = GainsFromParams(p, /*synchronized=*/false);
  law.feedback = {Shape::kTanh, 1.0};
  law.filter = {Shape::kTanh, 1.0};
  return std::make_unique<OutputFeedbackPd>(std::move(setup), std::move(law));
}

}  // namespace

const ControllerInfo& SopdInfo() {
  static const ControllerInfo info{
      "sopd", "SOPD+ (Loria et al. 1997): saturated output-feedback PD+ with tanh, eq. (42)-(43)",
      &SopdParams, &MakeSopd};
  return info;
}

}  // namespace armbench
