// SPDX-License-Identifier: MIT
// The one table of observer plugins. Add an observer: one file in observers/, one line in
// registry.cc.
#pragma once

#include <string>
#include <vector>

#include "observers/observer.h"

namespace armbench {

// Sorted by name.
const std::vector<ObserverInfo>& ObserverRegistry();
// nullptr when unknown.
const ObserverInfo* FindObserver(const std::string& name);
// "a, b, c": the valid names, for error messages.
std::string ObserverNames();

}  // namespace armbench
