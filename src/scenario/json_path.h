// Dotted JSON paths for --set overrides, scenario variants and sweeps:
//   "duration", "controller.kp", "controller.kp[2]", "observers[0].k1",
//   "observers.*.nominal.mass_scale"
// A "*" (or "[*]") segment applies the assignment to every element of an array.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>

namespace armbench {

// Parses "PATH=JSON" (the value is JSON; when it is not valid JSON it is taken as a plain
// string, so --set controller.kind=sofpd_s works). Throws InputError naming `origin`.
std::pair<std::string, nlohmann::json> ParseAssignment(const std::string& text,
                                                       const std::string& origin);

// Sets `value` at `path` inside `doc`, creating missing objects. Array indices must exist.
// Throws InputError naming `origin` (e.g. "--set observers[4].k1=3") when the path cannot be
// followed (index out of range, indexing into a number, ...). Whether the field is valid is
// decided later by the scenario validator, which reports unknown fields.
void SetJsonPath(nlohmann::json& doc, const std::string& path, const nlohmann::json& value,
                 const std::string& origin);

}  // namespace armbench
