// SPDX-License-Identifier: MIT
#include "studies/observer/observer_pair.h"

#include "core/error.h"

namespace armbench {
namespace {

bool HasObserver(const Scenario& s, const std::string& id) {
  for (const auto& o : s.observers)
    if (o.id == id) return true;
  return false;
}

}  // namespace

void ObserverPair::Check(const SectionContext& c) const {
  for (const char* role : {"baseline", "proposed"}) {  // an explicit id must exist
    if (!c.section.contains(role)) continue;
    const std::string& id = std::string(role) == "baseline" ? baseline : proposed;
    if (!HasObserver(c.scenario, id))
      throw InputError(c.file, std::string("pair.") + role,
                       "expected the id of an observer of this scenario, got \"" + id + "\"");
  }
}

bool ObserverPair::WrittenFor(const Scenario& s) const {
  return HasObserver(s, baseline) && HasObserver(s, proposed);
}

StudySection ObserverPairSection() { return DeclareStudySection<ObserverPair>(); }

}  // namespace armbench
