// SPDX-License-Identifier: MIT
// `armbench init --study controller`: a starting controller study for any arm, sized to it.
#include <cmath>

#include "studies/controller/controller_study.h"

namespace armbench {

nlohmann::json ControllerInitScenario(const InitArm& arm) {
  nlohmann::json s;
  s["description"] = "Starting controller study for " + arm.stem +
                     " (armbench init): SOFPD+S from the centre of each joint's range (or the "
                     "keyframe 'home') to a quarter of its half-range away; gains a fifth of "
                     "the torque limit.";
  s["duration"] = 12.0;
  nlohmann::json q0;
  for (int j = 0; j < arm.layout.n; ++j)
    q0.push_back(std::round(arm.envelope.centre[j] * 1e4) / 1e4);
  s["initial"] = {{"q", q0}, {"qd", std::vector<double>(arm.layout.n, 0.0)}};
  s["plant"] = {{"torque_limit", "clamp"}};
  s["reference"] = SetpointReference(arm.envelope);
  s["controller"] = {{"kind", "sofpd_s"},
                     {"kp", GainsFromLimits(arm.layout.tau_max, 0.2, 10.0)},
                     {"kd", GainsFromLimits(arm.layout.tau_max, 0.2, 10.0)}};
  s["metrics"] = {{"from", 0.0}};
  s["report"] = "controller_study";
  s["variants"] = {{{"name", "sofpd_s"}, {"set", {{"controller.kind", "sofpd_s"}}}},
                   {{"name", "lopd_s"}, {"set", {{"controller.kind", "lopd_s"}}}}};
  return s;
}

}  // namespace armbench
