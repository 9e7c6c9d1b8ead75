// The observer pair of Table 2: pair.baseline / pair.proposed name observer ids; when no
// observer has that id, the first observer of that kind (so "linear" / "stsmo" find today's
// observers whatever their ids).
#pragma once

#include <string>

#include "scenario/scenario.h"

namespace armbench {

inline int FindPairObserver(const Scenario& s, const std::string& id_or_kind) {
  for (size_t i = 0; i < s.observers.size(); ++i)
    if (s.observers[i].id == id_or_kind) return static_cast<int>(i);
  for (size_t i = 0; i < s.observers.size(); ++i)
    if (s.observers[i].kind == id_or_kind) return static_cast<int>(i);
  return -1;
}

}  // namespace armbench
