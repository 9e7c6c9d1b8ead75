// SPDX-License-Identifier: MIT
#include "stats/summary.h"

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>

#include "core/error.h"

namespace armbench::stats {

double Mean(const std::vector<double>& x) {
  if (x.empty()) return 0;
  double s = 0;
  for (double v : x) s += v;
  return s / static_cast<double>(x.size());
}

double SampleSd(const std::vector<double>& x) {
  if (x.size() < 2) return 0;
  const double m = Mean(x);
  double ss = 0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

bool AllIdentical(const std::vector<double>& x) {
  if (x.size() < 2) return false;
  for (double v : x)
    if (!(v == x[0])) return false;
  return true;
}

Interval AsOneRun(Interval i) {
  i.low = i.high = i.estimate;
  i.se = 0;
  i.defined = false;
  i.identical = true;
  return i;
}

namespace {

double TQuantile(double level, int n) {
  boost::math::students_t t(n - 1);
  return boost::math::quantile(t, 1 - (1 - level) / 2);
}

}  // namespace

Interval MeanInterval(const std::vector<double>& x, double level) {
  ARMBENCH_DEMAND(level > 0 && level < 1);
  Interval r;
  r.n = static_cast<int>(x.size());
  r.estimate = r.low = r.high = Mean(x);
  if (r.n < 2) return r;
  r.se = SampleSd(x) / std::sqrt(static_cast<double>(r.n));
  const double half = TQuantile(level, r.n) * r.se;
  r.low = r.estimate - half;
  r.high = r.estimate + half;
  r.defined = true;
  return r;
}

Interval PairedDifferenceInterval(const std::vector<double>& a, const std::vector<double>& b,
                                  double level) {
  ARMBENCH_DEMAND(a.size() == b.size());
  std::vector<double> d(a.size());
  for (size_t k = 0; k < a.size(); ++k) d[k] = a[k] - b[k];
  return MeanInterval(d, level);
}

Interval WilsonInterval(int successes, int trials, double level) {
  ARMBENCH_DEMAND(trials >= 0 && successes >= 0 && successes <= trials);
  Interval r;
  r.n = trials;
  if (trials == 0) return r;
  const double n = trials, p = successes / n;
  const double z = boost::math::quantile(boost::math::normal(), 1 - (1 - level) / 2);
  const double denom = 1 + z * z / n;
  const double centre = (p + z * z / (2 * n)) / denom;
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom;
  r.estimate = p;
  r.low = std::max(0.0, centre - half);
  r.high = std::min(1.0, centre + half);
  r.se = std::sqrt(p * (1 - p) / n);
  r.defined = true;
  return r;
}

Interval PredictionInterval(const std::vector<double>& x, double level) {
  Interval r = MeanInterval(x, level);
  if (!r.defined) return r;
  const double half = TQuantile(level, r.n) * SampleSd(x) * std::sqrt(1 + 1.0 / r.n);
  r.low = r.estimate - half;
  r.high = r.estimate + half;
  return r;
}

}  // namespace armbench::stats
