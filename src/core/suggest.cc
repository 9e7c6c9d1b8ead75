// SPDX-License-Identifier: MIT
#include "core/suggest.h"

#include <algorithm>

namespace armbench {

size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

namespace {
std::string WithoutDashes(const std::string& s) {
  const size_t k = s.find_first_not_of('-');
  return k == std::string::npos ? "" : s.substr(k);
}
}  // namespace

std::vector<std::string> NearestWords(const std::string& typed,
                                      const std::vector<std::string>& known) {
  const std::string t = WithoutDashes(typed);
  const size_t limit = std::clamp<size_t>(t.size() / 3, 1, 3);
  size_t best = limit + 1;
  std::vector<std::string> nearest;
  for (const std::string& k : known) {
    const std::string w = WithoutDashes(k);
    // The distance is at least the difference in length: no quadratic table for a word that
    // cannot be near (a fuzzer's megabyte-long key).
    if ((t.size() > w.size() ? t.size() - w.size() : w.size() - t.size()) > limit) continue;
    const size_t d = EditDistance(t, w);
    if (d < best) {
      best = d;
      nearest.clear();
    }
    if (d == best && std::find(nearest.begin(), nearest.end(), k) == nearest.end())
      nearest.push_back(k);
  }
  return nearest;
}

std::string DidYouMean(const std::string& typed, const std::vector<std::string>& known) {
  const std::vector<std::string> near = NearestWords(typed, known);
  if (near.empty()) return "";
  std::string s = " did you mean ";
  for (size_t i = 0; i < near.size(); ++i)
    s += (i == 0 ? "" : (i + 1 == near.size() ? " or " : ", ")) + ("'" + near[i] + "'");
  return s + "?";
}

std::string ExpectedOneOf(const std::string& typed, const std::vector<std::string>& known) {
  std::string list;
  for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
  // A guess among three or more ("k4": k1, k2 or k3) says nothing the list does not.
  const std::string hint =
      NearestWords(typed, known).size() <= 2 ? DidYouMean(typed, known) : std::string();
  return "expected one of: " + list + (hint.empty() ? "" : ";" + hint);
}

std::string ExpectedOneOf(const std::string& typed, const std::string& joined_names) {
  std::vector<std::string> known;
  for (size_t from = 0; from <= joined_names.size();) {
    const size_t comma = std::min(joined_names.find(", ", from), joined_names.size());
    if (comma > from) known.push_back(joined_names.substr(from, comma - from));
    from = comma + 2;
  }
  return ExpectedOneOf(typed, known);
}

}  // namespace armbench
