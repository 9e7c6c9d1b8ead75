// SPDX-License-Identifier: MIT
#include "figures/series.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/error.h"

namespace armbench::figures {

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot read the file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, "", std::string("expected JSON: ") + e.what());
  }
}

std::vector<std::vector<double>> Envelope(const std::vector<double>& t,
                                          const std::vector<std::vector<double>>& columns,
                                          size_t begin, size_t end, size_t buckets) {
  std::vector<std::vector<double>> out(columns.size() + 1);
  end = std::min(end, t.size());
  if (begin >= end) return out;
  if (end - begin < 2 * buckets) {
    out[0].assign(t.begin() + begin, t.begin() + end);
    for (size_t c = 0; c < columns.size(); ++c)
      out[c + 1].assign(columns[c].begin() + begin, columns[c].begin() + end);
    return out;
  }
  const size_t n = end - begin;
  for (size_t b = 0; b < buckets; ++b) {
    const size_t lo = begin + b * n / buckets, hi = begin + (b + 1) * n / buckets;
    out[0].push_back(t[lo]);
    out[0].push_back(t[(lo + hi) / 2]);
    for (size_t c = 0; c < columns.size(); ++c) {
      const auto [mn, mx] = std::minmax_element(columns[c].begin() + lo, columns[c].begin() + hi);
      out[c + 1].push_back(*mn);
      out[c + 1].push_back(*mx);
    }
  }
  return out;
}

double Quantile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double x = p * static_cast<double>(v.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(x));
  if (i + 1 >= v.size()) return v.back();
  return v[i] + (x - static_cast<double>(i)) * (v[i + 1] - v[i]);
}

double FreedmanDiaconisWidth(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  const double iqr = Quantile(v, 0.75) - Quantile(v, 0.25);
  return 2 * iqr / std::cbrt(static_cast<double>(v.size()));
}

size_t RowAt(const std::vector<double>& t, double time) {
  return static_cast<size_t>(std::lower_bound(t.begin(), t.end(), time - 1e-12) - t.begin());
}

}  // namespace armbench::figures
