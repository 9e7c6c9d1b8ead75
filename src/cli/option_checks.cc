// SPDX-License-Identifier: MIT
#include "cli/option_checks.h"

#include <string>

namespace armbench {

CLI::Validator WholeNumberIn(long low, long high) {
  const std::string range = std::to_string(low) + ".." + std::to_string(high);
  return CLI::Validator(
      [low, high, range](std::string& text) -> std::string {
        const std::string expected = "expected an integer " + range + ", got " + text;
        // At most 18 digits: the value fits a long before the range check.
        if (text.empty() || text.size() > 18 ||
            text.find_first_not_of("0123456789") != std::string::npos)
          return expected;
        const long value = std::stol(text);
        return value < low || value > high ? expected : std::string();
      },
      "INT in " + range);
}

}  // namespace armbench
