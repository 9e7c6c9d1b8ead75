// SPDX-License-Identifier: MIT
// SOFPD+ (Wang, Su, Zhang 2017; controller paper eq. (39), Remark 6): SOFPD+S with lambda = 0
// and Ke = 0,
//   tau = g(q) - Kp Sat^a1(e) - Kd Sat^a1(v),  v = q_c + B q,  q_c' = -A Sig^a2(q_c + B q)
// (or Sat^a2 with filter = "sat", Remark 2).
#include "controllers/output_feedback_pd.h"

namespace armbench {
namespace {

std::vector<ParamSpec> SofpdParams() {
  using namespace ofpd_params;
  return {Kp(), Kd(), FilterA(), FilterB(), A1(), A2(), Filter()};
}

std::unique_ptr<Controller> MakeSofpd(PluginSetup setup, const ParamValues& p) {
  OutputFeedbackPdLaw law = GainsFromParams(p, /*synchronized=*/false);
  law.feedback = {Shape::kSat, p.Number("a1")};
  law.filter = FiniteTimeFilter(p);
  return std::make_unique<OutputFeedbackPd>(std::move(setup), std::move(law));
}

}  // namespace

const ControllerInfo& SofpdInfo() {
  static const ControllerInfo info{
      "sofpd", "SOFPD+: saturated output-feedback finite-time PD+ (no synchronization), eq. (39)",
      &SofpdParams, &MakeSofpd};
  return info;
}

}  // namespace armbench
