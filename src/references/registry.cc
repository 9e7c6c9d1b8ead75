// The reference-kind table, sorted by name.

#include "references/reference.h"

#include "plugins/registry_table.h"

namespace armbench {

const ReferenceInfo& SetpointInfo();
const ReferenceInfo& SinusoidInfo();

const std::vector<ReferenceInfo>& ReferenceRegistry() {
  static const std::vector<ReferenceInfo> table =
      SortedByName<ReferenceInfo>({SetpointInfo(), SinusoidInfo()});
  return table;
}

const ReferenceInfo* FindReference(const std::string& name) {
  return FindByName(ReferenceRegistry(), name);
}

std::string ReferenceNames() { return JoinNames(ReferenceRegistry()); }

}  // namespace armbench
