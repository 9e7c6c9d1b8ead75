// "Did you mean ...?" for a misspelled subcommand or option.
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

}  // namespace armbench
