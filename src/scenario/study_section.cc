// SPDX-License-Identifier: MIT
#include "scenario/study_section.h"

#include "scenario/scenario.h"

namespace armbench {
namespace study_section_detail {

const StudySectionValues& ValuesOf(const Scenario& s) { return s.study_sections; }
StudySectionValues& MutableValuesOf(Scenario& s) { return s.study_sections; }
int JointsOf(const Scenario& s) { return s.n; }

}  // namespace study_section_detail
}  // namespace armbench
