// SPDX-License-Identifier: MIT
// The scenario schema: every section's fields as ParamSpec lists, derived from the config
// structs' field lists (Scenario::Serialize, scenario/field.h). Used by the validator, by
// `armbench list --schema` and checked against docs/scenario.md by a test.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "plugins/params.h"

namespace armbench {

// Bounds checked at load (docs/scenario.md, "Bounds"). Integers are range-checked as doubles,
// before any conversion.
constexpr double kMaxSteps = 1e8;                     // steps of one run (duration / timestep)
constexpr double kMaxSeed = 9007199254740991.0;       // 2^53 - 1: every integer below is exact
constexpr double kMaxRecordBytes = 4.0 * (1u << 30);  // 4 GiB: the in-memory record of one run
constexpr size_t kMaxObservers = 32;
constexpr size_t kMaxRuns = 100000;  // variants, or sweep combinations (product of axis sizes)
// initial.perturbation / roundoff_check.size [rad]: round-off, not a physical offset (the
// ER3's encoder count is 4e-7 rad); above this it would be a different initial state.
constexpr double kMaxInitialPerturbation = 1e-6;
constexpr double kMaxPerturbationDraw = 1e6;
constexpr double kMaxRoundoffRuns = 64;  // copies of a round-off check

struct SchemaSection {
  std::string path;  // "" (top level), "plant", "sensors.position", ...
  std::string meaning;
  std::vector<ParamSpec> fields;         // leaf fields of this section
  std::vector<std::string> subsections;  // object/array-valued keys handled separately
};

struct StudyCatalog;

// Every section, with the `report` choices of `studies` (`armbench list --schema`, the docs,
// the fuzz dictionary, the top level's validation).
std::vector<SchemaSection> ScenarioSchema(std::shared_ptr<const StudyCatalog> studies);
// One section, without the `report` choices (they are the only part that depends on the
// studies): its fields' rules and defaults, built once per process.
const SchemaSection& SchemaFor(const std::string& path);

}  // namespace armbench
