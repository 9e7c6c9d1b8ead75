// The observer table: one line per plugin, sorted by name. The list of valid names in
// messages and in `armbench list` is derived from it.
#include "observers/registry.h"

#include <algorithm>

namespace armbench {

// Each plugin file defines its Info(); declared here so the table is the only place to edit.
const ObserverInfo& LinearObserverInfo();
const ObserverInfo& MomentumObserverInfo();
const ObserverInfo& StsmoInfo();

const std::vector<ObserverInfo>& ObserverRegistry() {
  static const std::vector<ObserverInfo> table = [] {
    std::vector<ObserverInfo> t = {
        LinearObserverInfo(),
        MomentumObserverInfo(),
        StsmoInfo(),
    };
    std::sort(t.begin(), t.end(), [](const auto& a, const auto& b) {
      return std::string(a.name) < std::string(b.name);
    });
    return t;
  }();
  return table;
}

const ObserverInfo* FindObserver(const std::string& name) {
  for (const auto& info : ObserverRegistry())
    if (name == info.name) return &info;
  return nullptr;
}

std::string ObserverNames() {
  std::string s;
  for (const auto& info : ObserverRegistry()) s += (s.empty() ? "" : ", ") + std::string(info.name);
  return s;
}

}  // namespace armbench
