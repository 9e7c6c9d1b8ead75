// SPDX-License-Identifier: MIT
// The one table of controller plugins. Add a controller: one file in controllers/, one line
// in registry.cc.
#pragma once

#include <string>
#include <vector>

#include "controllers/controller.h"

namespace armbench {

// Sorted by name.
const std::vector<ControllerInfo>& ControllerRegistry();
// nullptr when unknown.
const ControllerInfo* FindController(const std::string& name);
// "a, b, c": the valid names, for error messages.
std::string ControllerNames();

}  // namespace armbench
