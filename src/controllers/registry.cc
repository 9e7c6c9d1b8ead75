// SPDX-License-Identifier: MIT
// The controller table: one line per plugin, sorted by name. The list of valid names in
// messages and in `armbench list` is derived from it.
#include "controllers/registry.h"

#include "plugins/registry_table.h"

namespace armbench {

// One line per plugin, X(<the Info function its file defines>). The line both declares
// `const ControllerInfo& <Name>Info()` and puts it in the table (sorted by name), so it is the
// only place to edit.
// clang-format off
#define ARMBENCH_CONTROLLER_TABLE(X) \
  X(PdGravityInfo) \
  X(LopdSInfo) \
  X(SofpdInfo) \
  X(SofpdSInfo) \
  X(SopdInfo) \
  X(SopdSInfo) \
  /* a new controller: one line above this one */
// clang-format on

#define ARMBENCH_DECLARE_CONTROLLER(info) const ControllerInfo& info();
ARMBENCH_CONTROLLER_TABLE(ARMBENCH_DECLARE_CONTROLLER)
#undef ARMBENCH_DECLARE_CONTROLLER

const std::vector<ControllerInfo>& ControllerRegistry() {
#define ARMBENCH_CONTROLLER_ENTRY(info) info(),
  static const std::vector<ControllerInfo> table =
      SortedByName<ControllerInfo>({ARMBENCH_CONTROLLER_TABLE(ARMBENCH_CONTROLLER_ENTRY)});
#undef ARMBENCH_CONTROLLER_ENTRY
  return table;
}

const ControllerInfo* FindController(const std::string& name) {
  return FindByName(ControllerRegistry(), name);
}

std::string ControllerNames() { return JoinNames(ControllerRegistry()); }

}  // namespace armbench
