// SPDX-License-Identifier: MIT
// What the engine hands a plugin when it builds it, once, at load time.
#pragma once

#include <memory>
#include <string>

#include "model/arm_model.h"
#include "model/nominal_dynamics.h"
#include "plugins/params.h"

namespace armbench {

struct PluginSetup {
  int n = 0;         // number of joints
  double dt = 1e-3;  // control period [s] (control_period_steps x timestep)
  ArmLayout layout;  // joint names, torque limits tau_max of the plant
  // The plugin's own model of the arm (by default the plant's MJCF with the plant's friction;
  // see the scenario's "nominal" block): its own scratch mjData over a compiled model shared
  // read-only (model/model_cache.h). Owned by the plugin after Make.
  std::unique_ptr<NominalDynamics> nominal;
};

}  // namespace armbench
