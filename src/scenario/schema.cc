// SPDX-License-Identifier: MIT
#include "scenario/schema.h"

#include "core/error.h"
#include "scenario/field_archives.h"
#include "scenario/scenario.h"

namespace armbench {

std::vector<SchemaSection> ScenarioSchema(std::shared_ptr<const StudyCatalog> studies) {
  SchemaArchive a;
  auto scratch = std::make_unique<Scenario>();  // on the heap: a Scenario is large
  scratch->studies = std::move(studies);
  scratch->Serialize(&a);
  return a.Take();
}

const SchemaSection& SchemaFor(const std::string& path) {
  static const std::vector<SchemaSection> schema = ScenarioSchema(nullptr);
  for (const auto& s : schema)
    if (s.path == path) return s;
  ARMBENCH_DEMAND(false && "unknown schema section");
  return schema.front();
}

}  // namespace armbench
