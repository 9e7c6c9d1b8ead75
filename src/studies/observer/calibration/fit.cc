// SPDX-License-Identifier: MIT
#include "studies/observer/calibration/fit.h"

#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "runner/parallel_for.h"
#include "studies/observer/calibration/probe.h"

namespace armbench::calibration {
using nlohmann::json;

std::string Significant(double v, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
  return buf;
}

namespace {

auto StatisticAt(const Scenario& base, const FitSpec& spec, SeedFit& fit) {
  return [&base, &spec, &fit](double log_value) {
    ++fit.runs;
    return Statistic(
        ProbeMetrics(ProbeScenario(base, spec.parameter, std::exp(log_value), fit.seed)),
        spec.statistic, base.file + ": --statistic " + spec.statistic);
  };
}

// The statistic at both ends of the bracket; throws InputError when the bracket does not
// contain the target (or the statistic is not in metrics.json).
SeedFit BracketOneSeed(const Scenario& base, const FitSpec& spec, std::uint64_t seed) {
  SeedFit fit;
  fit.seed = seed;
  auto statistic_at = StatisticAt(base, spec, fit);
  fit.at_low = statistic_at(std::log(spec.low));
  fit.at_high = statistic_at(std::log(spec.high));
  const double fa = fit.at_low - spec.target, fb = fit.at_high - spec.target;
  if (!(fa * fb <= 0))  // also NaN
    throw InputError(base.file + ": --bracket " + FitNumber(spec.low) + "," + FitNumber(spec.high) +
                     ": does not contain the target " + FitNumber(spec.target) + " (seed " +
                     std::to_string(seed) + ": " + spec.statistic + " = " + FitNumber(fit.at_low) +
                     " at " + FitNumber(spec.low) + ", " + FitNumber(fit.at_high) + " at " +
                     FitNumber(spec.high) + ")");
  return fit;
}

// The root inside a bracket BracketOneSeed checked.
void SolveOneSeed(const Scenario& base, const FitSpec& spec, SeedFit& fit) {
  auto statistic_at = StatisticAt(base, spec, fit);
  const double a = std::log(spec.low), b = std::log(spec.high);
  const double fa = fit.at_low - spec.target, fb = fit.at_high - spec.target;
  double root = fa == 0 ? a : b;
  if (fa != 0 && fb != 0) {
    auto f = [&](double x) { return statistic_at(x) - spec.target; };
    auto tol = [&](double l, double h) { return std::fabs(h - l) <= spec.log_tolerance; };
    std::uintmax_t max_iter = 60;
    const auto bracket = boost::math::tools::toms748_solve(f, a, b, fa, fb, tol, max_iter);
    root = 0.5 * (bracket.first + bracket.second);
  }
  fit.value = std::exp(root);
  fit.statistic = statistic_at(root);
}

}  // namespace

void CheckParameter(const Scenario& base, const std::string& parameter) {
  const json resolved = ResolvedScenarioJson(base);
  const json* node = FindPath(resolved, parameter);
  if (!node || !node->is_number())
    throw InputError(base.file + ": --parameter " + parameter +
                     ": expected a numeric field of the scenario (e.g. "
                     "sensors.position.noise_std)");
}

FitResult FitParameter(const Scenario& base, const FitSpec& spec,
                       const std::function<void()>& bracketed) {
  CheckParameter(base, spec.parameter);
  ARMBENCH_DEMAND(spec.low > 0 && spec.high > spec.low && spec.seeds >= 1);
  FitResult r;
  r.seeds.resize(spec.seeds);
  // Every seed's bracket first, so bad input (a statistic not in metrics.json, a bracket that
  // does not contain the target) is one line before any progress line.
  ParallelFor(r.seeds.size(), spec.jobs,
              [&](size_t k) { r.seeds[k] = BracketOneSeed(base, spec, spec.first_seed + k); });
  if (bracketed) bracketed();
  ParallelFor(r.seeds.size(), spec.jobs, [&](size_t k) { SolveOneSeed(base, spec, r.seeds[k]); });
  std::vector<double> logs;
  for (const SeedFit& f : r.seeds) logs.push_back(std::log(f.value));
  r.log_mean = stats::MeanInterval(logs);
  r.log_prediction = stats::PredictionInterval(logs);
  r.value = std::exp(r.log_mean.estimate);
  return r;
}

json FitResult::ToJson() const {
  json j;
  j["value"] = value;
  auto exp_interval = [](const stats::Interval& i) {
    return i.defined ? json{std::exp(i.low), std::exp(i.high)} : json(nullptr);
  };
  j["ci95"] = exp_interval(log_mean);
  j["prediction95"] = exp_interval(log_prediction);
  j["rule"] =
      "one root-find per seed; value = geometric mean of the per-seed fits; ci95 = Student-t 95% "
      "interval of mean(log fit), exponentiated; prediction95 = where one more seed's fit falls "
      "(t, sd sqrt(1 + 1/n), in log space)";
  json per = json::array();
  for (const SeedFit& f : seeds)
    per.push_back({{"seed", f.seed},
                   {"value", f.value},
                   {"statistic", f.statistic},
                   {"statistic_at_bracket", {f.at_low, f.at_high}},
                   {"runs", f.runs}});
  j["per_seed"] = per;
  return j;
}

}  // namespace armbench::calibration
