// SPDX-License-Identifier: MIT
// SOFPD+S, the controller paper's proposed law, eq. (16)-(18):
//   tau = g(q) - Kp Sat^a1(e) - Kd Sat^a1(v) - (I + lambda T)^T Ke Sat^a1(eps),
//   v = q_c + B q,  q_c' = -A Sig^a2(q_c + B q)   (filter = "sig", eq. 18)
//                   q_c' = -A Sat^a2(q_c + B q)   (filter = "sat", Remark 2 / eq. 38)
// with 0 < a1 < 1, a2 = (a1 + 1) / 2 unless given. Its torque is bounded a priori by eq. (22).
#include "controllers/output_feedback_pd.h"

namespace armbench {
namespace {

std::vector<ParamSpec> SofpdSParams() {
  using namespace ofpd_params;
  return {Kp(), Kd(), Ke(), FilterA(), FilterB(), Lambda(), A1(), A2(), Filter()};
}

std::unique_ptr<Controller> MakeSofpdS(PluginSetup setup, const ParamValues& p) {
  OutputFeedbackPdLaw law = GainsFromParams(p, /*synchronized=*/true);
  law.feedback = {Shape::kSat, p.Number("a1")};
  law.filter = FiniteTimeFilter(p);
  return std::make_unique<OutputFeedbackPd>(std::move(setup), std::move(law));
}

}  // namespace

const ControllerInfo& SofpdSInfo() {
  static const ControllerInfo info{
      "sofpd_s",
      "SOFPD+S: saturated output-feedback finite-time PD+ with synchronization, eq. (16)-(18)",
      &SofpdSParams, &MakeSofpdS};
  return info;
}

}  // namespace armbench
