#include "scenario/schema.h"

#include "core/error.h"
#include "scenario/disturbance_schema.h"
#include "scenario/field_archives.h"
#include "scenario/scenario.h"

namespace armbench {

const std::vector<SchemaSection>& ScenarioSchema() {
  static const std::vector<SchemaSection> schema = [] {
    std::vector<SchemaSection> s = SchemaOf<Scenario>();
    // disturbances / detection are parsed by their own code (scenario/disturbance_config.h), with
    // their own ParamSpec lists.
    s.front().subsections.push_back("disturbances");
    s.front().subsections.push_back("detection");
    s.push_back(DisturbancesSchema());
    s.push_back(DetectionSchema());
    return s;
  }();
  return schema;
}

const SchemaSection& SchemaFor(const std::string& path) {
  for (const auto& s : ScenarioSchema())
    if (s.path == path) return s;
  ARMBENCH_DEMAND(false && "unknown schema section");
  return ScenarioSchema().front();
}

}  // namespace armbench
