// SPDX-License-Identifier: MIT
// Calibration of one nuisance parameter: the value of one numeric scenario
// field (e.g. sensors.position.noise_std) at which one statistic of a run (e.g. the mean over
// joints of the baseline observer's RMS torque error) equals a target (e.g. the paper's row).
//
// Searched in log space (the parameter is a scale, > 0) on a bracket the caller gives, with
// Boost.Math's TOMS 748 root finder (bracketing, inverse cubic / quadratic interpolation with
// bisection safeguards), once per seed: each seed is its own noise realisation, so the spread
// of the per-seed fits is the calibration's own sampling variability. The fitted value is their
// geometric mean, with the Student-t 95 % interval of the mean of log(value) and the per-seed
// 95 % prediction interval (where one more seed's fit would fall).
#pragma once

#include <functional>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "stats/summary.h"

namespace armbench::calibration {

struct FitSpec {
  std::string parameter;  // scenario field, e.g. "sensors.position.noise_std"
  std::string statistic;  // metrics.json path (number or array: its mean)
  double target = 0;
  double low = 0, high = 0;  // bracket of the parameter, 0 < low < high
  int seeds = 8;
  std::uint64_t first_seed = 1;
  int jobs = 1;
  double log_tolerance = 1e-3;  // width of the final bracket in log(parameter): 0.1 %
};

struct SeedFit {
  std::uint64_t seed = 0;
  double value = 0;                // fitted parameter
  double statistic = 0;            // the statistic at `value` (a run there)
  double at_low = 0, at_high = 0;  // the statistic at the bracket's ends
  int runs = 0;                    // runs this seed's fit took
};

struct FitResult {
  std::vector<SeedFit> seeds;
  double value = 0;                // geometric mean of the per-seed fits
  stats::Interval log_mean;        // t interval of mean(log value)
  stats::Interval log_prediction;  // per-seed prediction interval of log(value)
  nlohmann::json ToJson() const;
};

// Throws InputError when the parameter is not a number of the scenario, the statistic is not
// in a run's metrics, or the bracket does not contain the target for some seed (naming it and
// the statistic at both ends); RunFailed when a run diverges. Writes nothing.
// `bracketed` is called once every seed's bracket holds the target (before the root finding).
FitResult FitParameter(const Scenario& base, const FitSpec& spec,
                       const std::function<void()>& bracketed = nullptr);

// `v` with `digits` significant digits (%g), for messages and reports.
std::string Significant(double v, int digits);
// The numbers of a fit's messages (brackets, targets, values): 6 significant digits.
inline std::string FitNumber(double v) { return Significant(v, 6); }
// The numbers of a calibration's report and its committed values: 4 significant digits.
inline std::string ReportNumber(double v) { return Significant(v, 4); }

// Throws InputError unless `parameter` names a number of the resolved scenario.
void CheckParameter(const Scenario& base, const std::string& parameter);

}  // namespace armbench::calibration
