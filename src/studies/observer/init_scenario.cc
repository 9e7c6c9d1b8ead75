// SPDX-License-Identifier: MIT
// `armbench init --study observer`: a starting observer study for any arm, sized to it.
#include <cstdio>
#include <string>

#include "studies/observer/observer_study.h"

namespace armbench {

nlohmann::json ObserverInitScenario(const InitArm& arm) {
  nlohmann::json s;
  char speed[32];
  std::snprintf(speed, sizeof(speed), "%g", arm.speed_limit);
  s["description"] =
      "Starting observer study for " + arm.stem +
      " (armbench init): excitation around each "
      "joint's centre of range (or the keyframe 'home'), amplitudes a quarter of its half-range, "
      "peak speed <= " +
      std::string(speed) +
      " rad/s; PD+ gains from the torque limits. "
      "Sensor and friction values are the ER3 study's: put in your arm's.";
  s["duration"] = 20.0;
  s["initial"] = {{"on_reference", true}};
  s["plant"] = {{"torque_limit", "clamp"}};
  s["sensors"] = {{"position", {{"noise_std", 2e-6}, {"resolution", 4e-7}}}};
  s["reference"] = ExcitationReference(arm.envelope, arm.speed_limit);
  s["controller"] = {{"kind", "pd_gravity"},
                     {"kp", GainsFromLimits(arm.layout.tau_max, 6.0, 200.0)},
                     {"kd", GainsFromLimits(arm.layout.tau_max, 0.3, 10.0)},
                     {"feedforward", true}};
  s["observers"] = {{{"kind", "linear"}, {"id", "linear"}},
                    {{"kind", "stsmo"}, {"id", "stsmo"}},
                    {{"kind", "momentum"}, {"id", "momentum"}}};
  s["report"] = "observer_table2";
  return s;
}

}  // namespace armbench
