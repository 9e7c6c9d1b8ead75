// The controller table: one line per plugin, sorted by name. The list of valid names in
// messages and in `armbench list` is derived from it.
#include "controllers/registry.h"

#include <algorithm>

namespace armbench {

// Each plugin file defines its Info(); declared here so the table is the only place to edit.
const ControllerInfo& PdGravityInfo();
const ControllerInfo& LopdSInfo();
const ControllerInfo& SofpdInfo();
const ControllerInfo& SofpdSInfo();
const ControllerInfo& SopdInfo();
const ControllerInfo& SopdSInfo();

const std::vector<ControllerInfo>& ControllerRegistry() {
  static const std::vector<ControllerInfo> table = [] {
    std::vector<ControllerInfo> t = {
        PdGravityInfo(), LopdSInfo(), SofpdInfo(), SofpdSInfo(), SopdInfo(), SopdSInfo(),
    };
    std::sort(t.begin(), t.end(), [](const auto& a, const auto& b) {
      return std::string(a.name) < std::string(b.name);
    });
    return t;
  }();
  return table;
}

const ControllerInfo* FindController(const std::string& name) {
  for (const auto& info : ControllerRegistry())
    if (name == info.name) return &info;
  return nullptr;
}

std::string ControllerNames() {
  std::string s;
  for (const auto& info : ControllerRegistry())
    s += (s.empty() ? "" : ", ") + std::string(info.name);
  return s;
}

}  // namespace armbench
