// SPDX-License-Identifier: MIT
// The shared mechanics of the three plugin tables (controllers, observers, references): each
// table is a list of Info entries sorted by name, from which lookup and the list of valid
// names in messages are derived.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

namespace armbench {

template <class Info>
std::vector<Info> SortedByName(std::vector<Info> table) {
  std::sort(table.begin(), table.end(),
            [](const Info& a, const Info& b) { return std::string(a.name) < b.name; });
  return table;
}

// nullptr when `name` is not in the table.
template <class Info>
const Info* FindByName(const std::vector<Info>& table, const std::string& name) {
  for (const auto& info : table)
    if (name == info.name) return &info;
  return nullptr;
}

// "a, b, c"
template <class Info>
std::string JoinNames(const std::vector<Info>& table) {
  std::string s;
  for (const auto& info : table) s += (s.empty() ? "" : ", ") + std::string(info.name);
  return s;
}

}  // namespace armbench
