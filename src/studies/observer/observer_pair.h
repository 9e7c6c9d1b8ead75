// SPDX-License-Identifier: MIT
// The observer pair of Table 2: pair.baseline / pair.proposed name observer ids; when no
// observer has that id, the first observer of that kind (so "linear" / "stsmo" find today's
// observers whatever their ids).
#pragma once

#include <string>

#include "scenario/scenario.h"
#include "scenario/study_section.h"

namespace armbench {

// Scenario section `pair`: the observer pair compared with the paper (Table 2, T1-T4).
struct ObserverPair {
  static constexpr const char* kPath = "pair";
  std::string baseline = "linear", proposed = "stsmo";  // observer ids

  template <class Archive>
  void Serialize(Archive* a) {
    a->Section(kPath, "the observer pair compared with the paper (Table 2, T1-T4), by observer id");
    a->Visit("baseline", &baseline, Rule(),
             "observer id of the paper's baseline (linear observer)");
    a->Visit("proposed", &proposed, Rule(),
             "observer id of the paper's proposed observer (STSMO)");
  }
  // An id the document gives must be an observer's of the scenario.
  void Check(const SectionContext& c) const;
  // Written only where it names observers of the run (a rerun validates it): a controller
  // scenario keeps no default pair of observer ids it does not have.
  bool WrittenFor(const Scenario& s) const;
};

// Its table entry (the observer study's StudyInfo::sections).
StudySection ObserverPairSection();

inline int FindPairObserver(const Scenario& s, const std::string& id_or_kind) {
  for (size_t i = 0; i < s.observers.size(); ++i)
    if (s.observers[i].id == id_or_kind) return static_cast<int>(i);
  for (size_t i = 0; i < s.observers.size(); ++i)
    if (s.observers[i].kind == id_or_kind) return static_cast<int>(i);
  return -1;
}

}  // namespace armbench
