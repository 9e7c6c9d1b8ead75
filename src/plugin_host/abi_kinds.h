// SPDX-License-Identifier: MIT
// A loaded library's observer and controller kinds as the engine's ObserverInfo and
// ControllerInfo, so that they go everywhere a built-in goes. Each object the engine builds
// wraps one plugin object behind the C ABI; its Update() calls the plugin's update once and
// turns a non-finite output into a failure naming nothing but the reason (the engine names the
// plugin, as for a built-in's failure).
#pragma once

#include <memory>

#include "controllers/controller.h"
#include "observers/observer.h"
#include "plugin_host/plugin_library.h"

namespace armbench {

ObserverInfo ObserverKindInfo(std::shared_ptr<const PluginLibrary> library,
                              const armbench_observer_kind* kind);
ControllerInfo ControllerKindInfo(std::shared_ptr<const PluginLibrary> library,
                                  const armbench_controller_kind* kind);

}  // namespace armbench
