// The controller table: one line per plugin, sorted by name. The list of valid names in
// messages and in `armbench list` is derived from it.
#include "controllers/registry.h"

#include "plugins/registry_table.h"

namespace armbench {

// Each plugin file defines its Info(); declared here so the table is the only place to edit.
const ControllerInfo& PdGravityInfo();
const ControllerInfo& LopdSInfo();
const ControllerInfo& SofpdInfo();
const ControllerInfo& SofpdSInfo();
const ControllerInfo& SopdInfo();
const ControllerInfo& SopdSInfo();

const std::vector<ControllerInfo>& ControllerRegistry() {
  static const std::vector<ControllerInfo> table = SortedByName<ControllerInfo>({
      PdGravityInfo(),
      LopdSInfo(),
      SofpdInfo(),
      SofpdSInfo(),
      SopdInfo(),
      SopdSInfo(),
  });
  return table;
}

const ControllerInfo* FindController(const std::string& name) {
  return FindByName(ControllerRegistry(), name);
}

std::string ControllerNames() { return JoinNames(ControllerRegistry()); }

}  // namespace armbench
