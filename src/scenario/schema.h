// The scenario schema: every section's fields as ParamSpec lists. Used by the validator,
// by `armbench list` and checked against docs/scenario.md by a test.
#pragma once

#include <string>
#include <vector>

#include "plugins/params.h"

namespace armbench {

struct SchemaSection {
  std::string path;  // "" (top level), "plant", "sensors.position", ...
  std::string meaning;
  std::vector<ParamSpec> fields;         // leaf fields of this section
  std::vector<std::string> subsections;  // object/array-valued keys handled separately
};

const std::vector<SchemaSection>& ScenarioSchema();
const SchemaSection& SchemaFor(const std::string& path);

}  // namespace armbench
