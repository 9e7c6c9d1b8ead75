// SPDX-License-Identifier: MIT
// Small numeric helpers the figures share: reading a result directory's JSON, min/max envelopes
// for drawing long series compactly, quantiles and the Freedman-Diaconis bin width.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace armbench::figures {

// Parses path as JSON; throws InputError naming the file.
nlohmann::json ReadJson(const std::string& path);

// Min/max envelope of columns over rows [begin, end) in `buckets` equal index ranges: two rows
// per bucket (each column's min at the bucket's first time, its max at its middle time), so a
// chattering signal keeps its band and a smooth one its line. Returns {t, col...}. Ranges
// shorter than 2 x buckets are returned unchanged.
std::vector<std::vector<double>> Envelope(const std::vector<double>& t,
                                          const std::vector<std::vector<double>>& columns,
                                          size_t begin, size_t end, size_t buckets);

// A series' columns (one vector per column), as Envelope takes and returns them.
using Columns = std::vector<std::vector<double>>;
// Buckets of a full-length time-series figure: about one per PNG pixel column.
constexpr size_t kEnvelopeBuckets = 1500;
// Joint j's number in figure titles and column names: 1-based, as in the papers.
inline std::string JointNumber(int j) { return std::to_string(j + 1); }

// Quantile p in [0, 1] of v (linear interpolation between order statistics); v is copied.
double Quantile(std::vector<double> v, double p);
// Freedman-Diaconis bin width 2 IQR n^(-1/3); 0 when the IQR is 0.
double FreedmanDiaconisWidth(const std::vector<double>& v);

// Row index of the first time >= t (t sorted ascending).
size_t RowAt(const std::vector<double>& t, double time);

}  // namespace armbench::figures
