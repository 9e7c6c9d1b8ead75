// SPDX-License-Identifier: MIT
// Descriptive statistics and confidence intervals over replicates (free functions, no state).
// Quantiles come from Boost.Math (Student's t, the normal), never from hand-written tables.
#pragma once

#include <vector>

namespace armbench::stats {

double Mean(const std::vector<double>& x);
// Sample standard deviation (divisor n - 1); 0 for fewer than two values.
double SampleSd(const std::vector<double>& x);

// A two-sided interval around a point estimate. `defined` is false when the data cannot give
// one: a single replicate, or replicates that are one run repeated (`identical`, AsOneRun:
// e.g. every seed of a noise-free run is bit-identical, so n copies are evidence of one sample,
// not of n, and their zero-width "interval" would present round-off as a decided result). Then
// low = high = estimate and the estimate is a point estimate.
struct Interval {
  double estimate = 0;
  double low = 0, high = 0;
  double se = 0;  // standard error of the estimate (0 when undefined)
  int n = 0;
  bool defined = false;
  bool identical = false;  // the replicates are one run repeated: a point estimate
};

// True when x has at least two values and every one equals the first exactly.
bool AllIdentical(const std::vector<double>& x);

// `i` as the point estimate of one run repeated: identical, no interval, no standard error.
Interval AsOneRun(Interval i);

// Student-t interval for the mean of x at confidence `level` (e.g. 0.95):
// mean +- t_{1-(1-level)/2, n-1} * sd / sqrt(n) (zero width when every value is the same:
// whether that is one run repeated only the caller knows, AsOneRun).
Interval MeanInterval(const std::vector<double>& x, double level = 0.95);

// Paired difference a_k - b_k (same replicate k): the Student-t interval of its mean.
Interval PairedDifferenceInterval(const std::vector<double>& a, const std::vector<double>& b,
                                  double level = 0.95);

// Wilson score interval for a proportion of `successes` in `trials` at `level`:
// (p + z^2/2n +- z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n), z the normal quantile.
Interval WilsonInterval(int successes, int trials, double level = 0.95);

// Per-replicate prediction interval for one new replicate: mean +- t sd sqrt(1 + 1/n).
Interval PredictionInterval(const std::vector<double>& x, double level = 0.95);

}  // namespace armbench::stats
