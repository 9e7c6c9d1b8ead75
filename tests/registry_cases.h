// SPDX-License-Identifier: MIT
// Test cases derived from the plugin registries, so that adding a plugin (or a mode switch of
// one) adds cases instead of breaking a hand-kept list.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plugins/params.h"

namespace armbench::testing {

// The parameter sets every plugin is exercised with: its defaults, then each boolean
// parameter flipped (a mode switch such as momentum's use_tau_cmd).
inline std::vector<nlohmann::json> ModeVariants(const std::vector<ParamSpec>& specs) {
  std::vector<nlohmann::json> variants{nlohmann::json::object()};
  for (const ParamSpec& s : specs)
    if (s.kind == ParamKind::kBool && s.default_value.is_boolean())
      variants.push_back({{s.name, !s.default_value.get<bool>()}});
  return variants;
}

// "momentum" or "momentum use_tau_cmd=true", for traces.
inline std::string CaseName(const std::string& kind, const nlohmann::json& params) {
  std::string name = kind;
  for (auto it = params.begin(); it != params.end(); ++it)
    name += " " + it.key() + "=" + it.value().dump();
  return name;
}

}  // namespace armbench::testing
