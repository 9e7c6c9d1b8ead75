#include "scenario/study_section.h"

#include "core/error.h"
#include "scenario/scenario.h"

namespace armbench {
namespace study_section_detail {

nlohmann::json SectionObject(const nlohmann::json& doc, const std::string& path,
                             const std::string& file) {
  const nlohmann::json* node = &doc;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? dot : dot - start);
    const std::string here = path.substr(0, dot);
    if (!node->contains(key) || node->at(key).is_null()) return nullptr;
    node = &node->at(key);
    if (!node->is_object())
      throw InputError(file, here, "expected an object, got " + node->dump().substr(0, 60));
    if (dot == std::string::npos) return *node;
    start = dot + 1;
  }
}

const StudySectionValues& ValuesOf(const Scenario& s) { return s.study_sections; }
StudySectionValues& MutableValuesOf(Scenario& s) { return s.study_sections; }
int JointsOf(const Scenario& s) { return s.n; }

}  // namespace study_section_detail
}  // namespace armbench
