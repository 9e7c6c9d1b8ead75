#include "scenario/schema.h"

#include "core/error.h"
#include "scenario/field_archives.h"
#include "scenario/scenario.h"

namespace armbench {

const std::vector<SchemaSection>& ScenarioSchema() {
  static const std::vector<SchemaSection> schema = [] { return SchemaOf<Scenario>(); }();
  return schema;
}

const SchemaSection& SchemaFor(const std::string& path) {
  for (const auto& s : ScenarioSchema())
    if (s.path == path) return s;
  ARMBENCH_DEMAND(false && "unknown schema section");
  return ScenarioSchema().front();
}

}  // namespace armbench
