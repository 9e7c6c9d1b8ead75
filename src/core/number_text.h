// SPDX-License-Identifier: MIT
// Numbers for reading in text tables. A table's fixed-point format ("%8.4f") is right for the
// torques and times it was made for and unreadable past them (1e308 N m in "%8.4f" is 313
// characters): from kFixedPointLimit on, the same width prints in %g style with at least four
// significant digits (trailing zeros kept, so a column keeps its shape).
#pragma once

#include <string>

namespace armbench {

constexpr double kFixedPointLimit = 1e6;

// `format` holds one "%[flags][width][.precision]f" conversion and any literal text around it
// ("%%" included), as passed to printf. Non-finite values print as inf, -inf or nan.
std::string ReadableNumber(const char* format, double v);
// "%.<decimals>f", the same rule.
std::string FormatForReading(double v, int decimals);

}  // namespace armbench
