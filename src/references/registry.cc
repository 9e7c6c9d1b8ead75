// The reference-kind table, sorted by name.
#include <algorithm>

#include "references/reference.h"

namespace armbench {

const ReferenceInfo& SetpointInfo();
const ReferenceInfo& SinusoidInfo();

const std::vector<ReferenceInfo>& ReferenceRegistry() {
  static const std::vector<ReferenceInfo> table = [] {
    std::vector<ReferenceInfo> t = {SetpointInfo(), SinusoidInfo()};
    std::sort(t.begin(), t.end(),
              [](const auto& a, const auto& b) { return std::string(a.name) < b.name; });
    return t;
  }();
  return table;
}

const ReferenceInfo* FindReference(const std::string& name) {
  for (const auto& info : ReferenceRegistry())
    if (name == info.name) return &info;
  return nullptr;
}

std::string ReferenceNames() {
  std::string s;
  for (const auto& info : ReferenceRegistry())
    s += (s.empty() ? "" : ", ") + std::string(info.name);
  return s;
}

}  // namespace armbench
