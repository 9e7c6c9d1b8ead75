// What the scenario layer needs to know about studies, declared here (below the studies) and
// defined by the one table of studies (src/studies/registry.cc), so the schema's `report`
// choices and the load-time check of a study's shape come from that table and nothing in
// scenario/ names a study. (Dependency inversion: scenario/ includes nothing from studies/.)
#pragma once

#include <string>
#include <vector>

namespace armbench {

struct Scenario;

// The valid values of `report`, in table order ("none" first).
const std::vector<std::string>& StudyNames();
// Throws InputError (one line naming the file and `report`) when the scenario's study does not
// accept a scenario of this shape. `report` is known to be one of StudyNames().
void CheckStudyAccepts(const Scenario& s, const std::string& file);
// The `report` a variant or sweep child of a scenario with this report records (a child
// rerun alone makes only the report a single run makes).
std::string ChildReport(const std::string& report);

}  // namespace armbench
