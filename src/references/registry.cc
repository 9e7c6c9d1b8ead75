// SPDX-License-Identifier: MIT
// The reference-kind table, sorted by name.

#include "references/reference.h"

#include "plugins/registry_table.h"

namespace armbench {

// One line per plugin, X(<the Info function its file defines>). The line both declares
// `const ReferenceInfo& <Name>Info()` and puts it in the table (sorted by name), so it is the
// only place to edit.
// clang-format off
#define ARMBENCH_REFERENCE_TABLE(X) \
  X(ExcitationInfo) \
  X(RangeSetpointInfo) \
  X(SetpointInfo) \
  X(SinusoidInfo) \
  /* a new reference: one line above this one */
// clang-format on

#define ARMBENCH_DECLARE_REFERENCE(info) const ReferenceInfo& info();
ARMBENCH_REFERENCE_TABLE(ARMBENCH_DECLARE_REFERENCE)
#undef ARMBENCH_DECLARE_REFERENCE

const std::vector<ReferenceInfo>& ReferenceRegistry() {
#define ARMBENCH_REFERENCE_ENTRY(info) info(),
  static const std::vector<ReferenceInfo> table =
      SortedByName<ReferenceInfo>({ARMBENCH_REFERENCE_TABLE(ARMBENCH_REFERENCE_ENTRY)});
#undef ARMBENCH_REFERENCE_ENTRY
  return table;
}

const ReferenceInfo* FindReference(const std::string& name) {
  return FindByName(ReferenceRegistry(), name);
}

ReferenceSetup MakeReferenceSetup(const mjModel* m, const ArmLayout& layout,
                                  double control_period) {
  return {layout.n, control_period, RangeEnvelope(m, layout)};
}

std::string ReferenceNames() { return JoinNames(ReferenceRegistry()); }

}  // namespace armbench
