// The observer table: one line per plugin, sorted by name. The list of valid names in
// messages and in `armbench list` is derived from it.
#include "observers/registry.h"

#include "plugins/registry_table.h"

namespace armbench {

// Each plugin file defines its Info(); declared here so the table is the only place to edit.
const ObserverInfo& LinearObserverInfo();
const ObserverInfo& MomentumObserverInfo();
const ObserverInfo& StsmoInfo();

const std::vector<ObserverInfo>& ObserverRegistry() {
  static const std::vector<ObserverInfo> table = SortedByName<ObserverInfo>({
      LinearObserverInfo(),
      MomentumObserverInfo(),
      StsmoInfo(),
  });
  return table;
}

const ObserverInfo* FindObserver(const std::string& name) {
  return FindByName(ObserverRegistry(), name);
}

std::string ObserverNames() { return JoinNames(ObserverRegistry()); }

}  // namespace armbench
