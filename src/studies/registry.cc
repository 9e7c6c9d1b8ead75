// The study table: one line per study, in the order of the `report` choices. The schema's
// choices, the load-time shape check and the figures of a result directory come from it.
// Add a study: one folder src/studies/<name>/ defining its StudyInfo, one line here.
#include "core/error.h"
#include "plugins/registry_table.h"
#include "runner/metric_units.h"
#include "scenario/study_choices.h"
#include "studies/study.h"

namespace armbench {

// Each study folder defines its Info(); declared here so the table is the only place to edit.
const StudyInfo& NoStudyInfo();              // studies/no_study.cc
const StudyInfo& ObserverTable2StudyInfo();  // studies/observer/
const StudyInfo& ControllerStudyInfo();      // studies/controller/
const StudyInfo& NoiseStudyInfo();           // studies/observer/ (report "sweep")
const StudyInfo& CollisionStudyInfo();       // studies/collision/

const std::vector<StudyInfo>& StudyRegistry() {
  static const std::vector<StudyInfo> table = {
      NoStudyInfo(),
      ObserverTable2StudyInfo(),
      ControllerStudyInfo(),
      NoiseStudyInfo(),
      CollisionStudyInfo(),
  };
  return table;
}

const StudyInfo* FindStudy(const std::string& name) { return FindByName(StudyRegistry(), name); }

nlohmann::json ResultUnits(const nlohmann::json& metrics) {
  nlohmann::json units = MetricUnits();
  for (const StudyInfo& s : StudyRegistry())
    if (s.units) s.units(metrics, units);
  return units;
}

const std::vector<std::string>& StudyNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const StudyInfo& s : StudyRegistry()) v.push_back(s.name);
    return v;
  }();
  return names;
}

void CheckStudyAccepts(const Scenario& s, const std::string& file) {
  const StudyInfo* study = FindStudy(s.report);
  ARMBENCH_DEMAND(study);  // the schema checked the choice
  if (study->accepts) study->accepts(s, file);
}

std::string ChildReport(const std::string& report) {
  const StudyInfo* study = FindStudy(report);
  return study && study->child_report ? study->child_report : "none";
}

}  // namespace armbench
