// SPDX-License-Identifier: MIT
// Names that become path components or CSV column prefixes: the scenario `name`, variant
// names, sweep axis names and value labels, observer ids. One rule for all of them, checked at
// load, so no name can climb out of an output directory, hide a file or break a CSV header:
//   a single path component of [A-Za-z0-9._+=-], not starting with '.' or '-',
//   1..kMaxNameLength characters (kMaxScenarioNameLength for the scenario `name`, which for a
//   variant or sweep child is "<parent name>.<label>").
#pragma once

#include <string>

namespace armbench {

constexpr size_t kMaxNameLength = 100;
constexpr size_t kMaxScenarioNameLength = 200;  // leaves room for ".tmp-<pid>" under NAME_MAX

// Empty when `name` follows the rule; otherwise what is wrong, e.g. "contains '/'".
std::string NameProblem(const std::string& name, size_t max_length = kMaxNameLength);

// Throws InputError(file, path, ...) when `name` breaks the rule.
void CheckName(const std::string& name, const std::string& file, const std::string& path,
               size_t max_length = kMaxNameLength);

// Maps any text (a sweep value's JSON, a file stem) deterministically into the alphabet:
// every other byte becomes '_', a leading '.' or '-' gets a '_' in front, "" becomes "_".
// Different texts may map to the same name; callers check for collisions.
std::string SafeName(const std::string& text);

// True when `text` is well-formed UTF-8 (JSON strings must be).
bool IsValidUtf8(const std::string& text);

}  // namespace armbench
