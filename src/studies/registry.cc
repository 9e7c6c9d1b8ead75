// SPDX-License-Identifier: MIT
// The study table: one line per study, in the order of the `report` choices. The schema's
// choices, the load-time shape check (both through the StudyCatalog the loaders are handed)
// and the figures of a result directory come from it.
// Add a study: one folder src/studies/<name>/ defining its StudyInfo, one line here.
#include "plugins/registry_table.h"
#include "runner/metric_units.h"
#include "scenario/study_catalog.h"
#include "studies/roundoff_check.h"
#include "studies/study.h"

namespace armbench {

// One line per study, X(<the function its folder defines>), in the order of the `report`
// choices. The line both declares `const StudyInfo& <Name>StudyInfo()` and puts it in the
// table, so it is the only place to edit.
// clang-format off
#define ARMBENCH_STUDY_TABLE(X) \
  X(NoStudyInfo) /* studies/no_study.cc */ \
  X(ObserverTable2StudyInfo) /* studies/observer/ */ \
  X(ControllerStudyInfo) /* studies/controller/ */ \
  X(NoiseStudyInfo) /* studies/observer/ (report "sweep") */ \
  X(CollisionStudyInfo) /* studies/collision/ */ \
  /* a new study: one line above this one */
// clang-format on

#define ARMBENCH_DECLARE_STUDY(info) const StudyInfo& info();
ARMBENCH_STUDY_TABLE(ARMBENCH_DECLARE_STUDY)
#undef ARMBENCH_DECLARE_STUDY

const std::vector<StudyInfo>& StudyRegistry() {
#define ARMBENCH_STUDY_ENTRY(info) info(),
  static const std::vector<StudyInfo> table = {ARMBENCH_STUDY_TABLE(ARMBENCH_STUDY_ENTRY)};
#undef ARMBENCH_STUDY_ENTRY
  return table;
}

const StudyInfo* FindStudy(const std::string& name) { return FindByName(StudyRegistry(), name); }

void MarkStudyEvents(const nlohmann::json& run_metrics, video::Track& track) {
  for (const StudyInfo& s : StudyRegistry())
    if (s.clip_marks) s.clip_marks(run_metrics, track);
}

nlohmann::json ResultUnits(const nlohmann::json& metrics) {
  nlohmann::json units = MetricUnits();
  for (const StudyInfo& s : StudyRegistry())
    if (s.units) s.units(metrics, units);
  return units;
}

const std::shared_ptr<const StudyCatalog>& RegisteredStudyCatalog() {
  static const std::shared_ptr<const StudyCatalog> catalog = [] {
    auto c = std::make_shared<StudyCatalog>();
    c->sections = {RoundoffCheckSection()};  // every study's run may hold a round-off check
    for (const StudyInfo& s : StudyRegistry()) {
      c->studies.push_back({s.name, s.accepts, s.child_report ? s.child_report : ""});
      c->sections.insert(c->sections.end(), s.sections.begin(), s.sections.end());
    }
    return c;
  }();
  return catalog;
}

}  // namespace armbench
