// SPDX-License-Identifier: MIT
// Checks of command-line option values that CLI11's own validators word badly: CLI::Range
// accepts "2.5" for an int option and then reports "not in range 1 to 100000", which hides that
// a whole number was expected.
#pragma once

#include <CLI/CLI.hpp>

namespace armbench {

// A whole number (decimal digits only) in [low, high]; otherwise the one-line usage error
// "--seeds: expected an integer 1..100000, got 2.5" (CLI11 prefixes the option's name).
CLI::Validator WholeNumberIn(long low, long high);

}  // namespace armbench
