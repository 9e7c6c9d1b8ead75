// SPDX-License-Identifier: MIT
// Dotted JSON paths for --set overrides, scenario variants and sweeps:
//   "duration", "controller.kp", "controller.kp[2]", "observers[0].k1",
//   "observers.*.nominal.mass_scale"
// A "*" (or "[*]") segment applies the assignment to every element of an array; a "[+]"
// segment appends a new element and assigns to it ("observers[+]={\"kind\":\"my_obs\"}").
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>

namespace armbench {

// The one override rule (--set, a variant's `set`, a sweep axis), JSON Merge Patch (RFC 7396):
// an object merges into an object key by key, recursively; null removes the key (its default
// applies again); any other value (number, string, array) replaces what is there. So
// {"controller": {"kind": "lopd_s"}} changes the kind and keeps the gains.
void MergeJson(nlohmann::json& target, const nlohmann::json& value);

// The patch p with MergeJson(from, p) == to (null for keys `to` lacks). Empty when equal.
nlohmann::json MergePatch(const nlohmann::json& from, const nlohmann::json& to);

// Parses "PATH=JSON" (the value is JSON; when it is not valid JSON it is taken as a plain
// string, so --set controller.kind=sofpd_s works). Throws InputError naming `origin`, also for
// ill-formed UTF-8, JSON nested too deep and duplicate keys.
std::pair<std::string, nlohmann::json> ParseAssignment(const std::string& text,
                                                       const std::string& origin);

// Merges `value` into `doc` at `path` (MergeJson), creating missing objects. Array indices
// must exist.
// Throws InputError naming `origin` (e.g. "--set observers[4].k1=3") when the path cannot be
// followed (index out of range, indexing into a number, ...). Whether the field is valid is
// decided later by the scenario validator, which reports unknown fields.
void SetJsonPath(nlohmann::json& doc, const std::string& path, const nlohmann::json& value,
                 const std::string& origin);

// The object at dotted section path `path` of a scenario document ("plant.friction"); null
// when absent (or null). A non-object on the way is bad input naming that path (InputError).
nlohmann::json ObjectAt(const nlohmann::json& doc, const std::string& path,
                        const std::string& file);

}  // namespace armbench
