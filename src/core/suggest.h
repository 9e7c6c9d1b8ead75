// SPDX-License-Identifier: MIT
// "Did you mean ...?" for a misspelled command, option, field name, plugin kind or choice.
#pragma once

#include <string>
#include <vector>

namespace armbench {

// Edit distance (Damerau-Levenshtein, optimal string alignment: an adjacent transposition costs
// one) between a and b.
size_t EditDistance(const std::string& a, const std::string& b);

// The known words nearest to `typed` within a distance that still reads as a typo (one edit per
// three characters, at least one, at most three); leading dashes are ignored. Empty when none.
std::vector<std::string> NearestWords(const std::string& typed,
                                      const std::vector<std::string>& known);

// " did you mean 'x'?" / " did you mean 'x' or 'y'?", or "" when nothing is near.
std::string DidYouMean(const std::string& typed, const std::vector<std::string>& known);

// "expected one of: a, b, c" and, when `typed` reads as a typo of one or two of them,
// "; did you mean 'b'?".
std::string ExpectedOneOf(const std::string& typed, const std::vector<std::string>& known);
// The same for a list already joined as "a, b, c" (the plugin tables' names).
std::string ExpectedOneOf(const std::string& typed, const std::string& joined_names);

}  // namespace armbench
