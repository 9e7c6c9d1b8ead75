// SPDX-License-Identifier: MIT
// The observer table: one line per plugin, sorted by name. The list of valid names in
// messages and in `armbench list` is derived from it.
#include "observers/registry.h"

#include "plugins/registry_table.h"

namespace armbench {

// One line per plugin, X(<the Info function its file defines>). The line both declares
// `const ObserverInfo& <Name>Info()` and puts it in the table (sorted by name), so it is the
// only place to edit.
// clang-format off
#define ARMBENCH_OBSERVER_TABLE(X) \
  X(LinearObserverInfo) \
  X(MomentumObserverInfo) \
  X(StsmoInfo) \
  /* a new observer: one line above this one */
// clang-format on

#define ARMBENCH_DECLARE_OBSERVER(info) const ObserverInfo& info();
ARMBENCH_OBSERVER_TABLE(ARMBENCH_DECLARE_OBSERVER)
#undef ARMBENCH_DECLARE_OBSERVER

const std::vector<ObserverInfo>& ObserverRegistry() {
#define ARMBENCH_OBSERVER_ENTRY(info) info(),
  static const std::vector<ObserverInfo> table =
      SortedByName<ObserverInfo>({ARMBENCH_OBSERVER_TABLE(ARMBENCH_OBSERVER_ENTRY)});
#undef ARMBENCH_OBSERVER_ENTRY
  return table;
}

const ObserverInfo* FindObserver(const std::string& name) {
  return FindByName(ObserverRegistry(), name);
}

std::string ObserverNames() { return JoinNames(ObserverRegistry()); }

}  // namespace armbench
