// SPDX-License-Identifier: MIT
#include "studies/observer/calibration/vector_fit.h"

#include <unsupported/Eigen/NonLinearOptimization>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "runner/parallel_for.h"
#include "studies/observer/calibration/fit.h"

namespace armbench::calibration {
using nlohmann::json;

std::string Unknown::Name() const {
  return component < 0 ? path : path + "[" + std::to_string(component) + "]";
}

namespace {

const char* StatusText(int status) {
  switch (status) {
    case 1:
      return "converged: relative reduction of the sum of squares below ftol";
    case 2:
      return "converged: relative step below xtol";
    case 3:
      return "converged: reduction below ftol and step below xtol";
    case 4:
      return "converged: residuals orthogonal to the Jacobian's columns";
    case 5:
      return "stopped: evaluation budget used";
    case 6:
    case 7:
    case 8:
      return "stopped: tolerance too small to improve";
    default:
      return "stopped: improper input";
  }
}

// The least-squares problem of one seed, in the form Eigen's LevenbergMarquardt calls: x =
// log(parameters), residual_i = log(statistic_i(exp x) / target_i).
class SeedProblem {
 public:
  using Scalar = double;
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;

  SeedProblem(const Scenario& base, const VectorFitSpec& spec, VectorSeedFit& fit)
      : base_(base), spec_(spec), fit_(fit) {}

  int inputs() const { return static_cast<int>(spec_.unknowns.size()); }
  int values() const { return static_cast<int>(spec_.target.size()); }

  // The log parameters at z: x = a + (b - a) / (1 + exp(-z)), inside the bracket [a, b] (log
  // LOW, log HIGH) for every z and smooth, so a step towards a bracket end can come back (a
  // clamp would leave the fit stuck on a flat residual there).
  Eigen::VectorXd LogValues(const Eigen::VectorXd& z) const {
    const double a = std::log(spec_.low), b = std::log(spec_.high);
    return (a + (b - a) / (1 + (-z.array()).exp())).matrix();
  }
  // The z of log parameters x strictly inside the bracket (kept 1e-6 of its width from the ends).
  Eigen::VectorXd ZOf(const Eigen::VectorXd& x) const {
    const double a = std::log(spec_.low), b = std::log(spec_.high);
    const Eigen::ArrayXd w = ((x.array() - a) / (b - a)).cwiseMax(1e-6).cwiseMin(1 - 1e-6);
    return (w / (1 - w)).log().matrix();
  }

  // The targets' statistics at exp(x): one run, or an earlier run's at the same point.
  const std::vector<double>& StatisticsAt(const Eigen::VectorXd& x) {
    for (const auto& [at, stats] : cache_)
      if (at.size() == x.size() && at == x) return stats;
    std::vector<double> values(x.size());
    for (Eigen::Index k = 0; k < x.size(); ++k) values[k] = std::exp(x[k]);
    ++fit_.runs;
    const json m =
        ProbeMetrics(ProbeScenario(base_, SettingsAt(spec_.unknowns, values), fit_.seed));
    if (cache_.size() >= 8) cache_.erase(cache_.begin());
    cache_.emplace_back(
        x, TargetStatistics(m, spec_, base_.file + ": --statistic " + spec_.statistic));
    return cache_.back().second;
  }

  Eigen::VectorXd Residual(const Eigen::VectorXd& x) {
    const std::vector<double>& s = StatisticsAt(x);
    Eigen::VectorXd r(values());
    for (int i = 0; i < values(); ++i) r[i] = std::log(s[i] / spec_.target[i]);
    return r;
  }

  // What the solver sees: the residual over z.
  int operator()(const Eigen::VectorXd& z, Eigen::VectorXd& residual) {
    residual = Residual(LogValues(z));
    return 0;
  }

  // Forward differences in x = log(parameter) (the residual at x is usually the accepted
  // point's, cached), then the chain rule dx/dz = (x - a)(b - x) / (b - a).
  int df(const Eigen::VectorXd& z, Eigen::MatrixXd& jacobian) {
    const double a = std::log(spec_.low), b = std::log(spec_.high);
    const Eigen::VectorXd x = LogValues(z);
    const Eigen::VectorXd r0 = Residual(x);
    Eigen::MatrixXd sensitivity(values(), inputs());
    for (int k = 0; k < inputs(); ++k) {
      Eigen::VectorXd xk = x;
      // Towards the bracket's inside, so no run is made outside it.
      const double step = xk[k] + spec_.log_step <= b ? spec_.log_step : -spec_.log_step;
      xk[k] += step;
      sensitivity.col(k) = (Residual(xk) - r0) / step;
      jacobian.col(k) = sensitivity.col(k) * ((x[k] - a) * (b - x[k]) / (b - a));
    }
    fit_.sensitivity = sensitivity;
    return 0;
  }

 private:
  const Scenario& base_;
  const VectorFitSpec& spec_;
  VectorSeedFit& fit_;
  std::vector<std::pair<Eigen::VectorXd, std::vector<double>>> cache_;
};

std::vector<double> Constant(size_t n, double v) { return std::vector<double>(n, v); }

// The statistics with every unknown at the bracket's ends; throws InputError when a target is
// not between them.
VectorSeedFit BracketVectorSeed(const Scenario& base, const VectorFitSpec& spec,
                                std::uint64_t seed) {
  VectorSeedFit fit;
  fit.seed = seed;
  const size_t u = spec.unknowns.size();
  const std::string origin = base.file + ": --statistic " + spec.statistic;
  auto at = [&](double v) {
    ++fit.runs;
    return TargetStatistics(
        ProbeMetrics(ProbeScenario(base, SettingsAt(spec.unknowns, Constant(u, v)), seed)), spec,
        origin);
  };
  fit.at_low = at(spec.low);
  fit.at_high = at(spec.high);
  for (size_t i = 0; i < spec.target.size(); ++i) {
    const double fa = fit.at_low[i] - spec.target[i], fb = fit.at_high[i] - spec.target[i];
    if (!(fa * fb <= 0))  // also NaN
      throw InputError(base.file + ": --bracket " + FitNumber(spec.low) + "," +
                       FitNumber(spec.high) + ": does not contain target " + std::to_string(i + 1) +
                       " (" + FitNumber(spec.target[i]) + ") of " + spec.statistic + " (seed " +
                       std::to_string(seed) + ": " + FitNumber(fit.at_low[i]) +
                       " with every parameter at " + FitNumber(spec.low) + ", " +
                       FitNumber(fit.at_high[i]) + " at " + FitNumber(spec.high) + ")");
  }
  return fit;
}

// Start: per unknown paired with its target (as many unknowns as targets), the log-log
// interpolation of that target between the bracket's ends; otherwise every unknown at the mean
// of the targets' interpolations.
Eigen::VectorXd Start(const VectorFitSpec& spec, const VectorSeedFit& fit) {
  const double a = std::log(spec.low), b = std::log(spec.high);
  std::vector<double> x(spec.target.size());
  for (size_t i = 0; i < x.size(); ++i) {
    const double la = std::log(fit.at_low[i]), lb = std::log(fit.at_high[i]);
    double w = la == lb ? 0.5 : (std::log(spec.target[i]) - la) / (lb - la);
    // Away from the ends, where the logistic map is flat.
    w = std::clamp(std::isfinite(w) ? w : 0.5, 0.05, 0.95);
    x[i] = a + w * (b - a);
  }
  const size_t u = spec.unknowns.size();
  Eigen::VectorXd start(u);
  double mean = 0;
  for (double v : x) mean += v / x.size();
  for (size_t k = 0; k < u; ++k) start[k] = u == x.size() ? x[k] : mean;
  return start;
}

void SolveVectorSeed(const Scenario& base, const VectorFitSpec& spec, VectorSeedFit& fit) {
  SeedProblem problem(base, spec, fit);
  Eigen::VectorXd z = problem.ZOf(Start(spec, fit));
  Eigen::LevenbergMarquardt<SeedProblem> lm(problem);
  lm.parameters.maxfev = spec.max_evaluations;
  lm.parameters.xtol = 1e-4;  // relative step of z
  lm.parameters.ftol = 1e-6;
  fit.status = lm.minimize(z);
  const Eigen::VectorXd x = problem.LogValues(z);
  fit.value.resize(x.size());
  for (Eigen::Index k = 0; k < x.size(); ++k) fit.value[k] = std::exp(x[k]);
  fit.statistic = problem.StatisticsAt(x);
}

json JsonArray(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(x);
  return a;
}

}  // namespace

std::vector<Unknown> ExpandUnknowns(const Scenario& base,
                                    const std::vector<std::string>& parameters) {
  std::vector<Unknown> unknowns;
  const json resolved = ResolvedScenarioJson(base);
  for (const std::string& given : parameters) {
    const bool per_joint = given.size() > 2 && given.compare(given.size() - 2, 2, "[]") == 0;
    const std::string path = per_joint ? given.substr(0, given.size() - 2) : given;
    const json* node = FindPath(resolved, path);
    const bool numbers =
        node && (node->is_number() || (node->is_array() && !node->empty() &&
                                       std::all_of(node->begin(), node->end(),
                                                   [](const json& v) { return v.is_number(); })));
    if (!numbers)
      throw InputError(base.file + ": --parameter " + given +
                       ": expected a numeric field of the scenario (e.g. "
                       "sensors.position.noise_std, or sensors.position.noise_std[] for one value "
                       "per joint)");
    for (const Unknown& u : unknowns)
      if (u.path == path) throw InputError(base.file + ": --parameter " + given + ": given twice");
    if (!per_joint) {
      if (!node->is_number())
        throw InputError(base.file + ": --parameter " + given +
                         ": holds one value per joint; expected " + given +
                         "[] (one unknown per joint) or a scalar field");
      unknowns.push_back({path, -1});
      continue;
    }
    // A per-joint field: the scenario must accept an array of n values there.
    try {
      ProbeScenario(base, Settings{{path, json(std::vector<double>(base.n, 1e-4))}}, base.seed);
    } catch (const InputError&) {
      throw InputError(base.file + ": --parameter " + given + ": expected a per-joint field (" +
                       std::to_string(base.n) + " values, one per joint)");
    }
    for (int k = 0; k < base.n; ++k) unknowns.push_back({path, k});
  }
  return unknowns;
}

Settings SettingsAt(const std::vector<Unknown>& unknowns, const std::vector<double>& values) {
  Settings settings;
  for (size_t k = 0; k < unknowns.size(); ++k) {
    const Unknown& u = unknowns[k];
    if (u.component < 0) {
      settings.push_back({u.path, values[k]});
      continue;
    }
    if (settings.empty() || settings.back().path != u.path)
      settings.push_back({u.path, json::array()});
    settings.back().value.push_back(values[k]);
  }
  return settings;
}

std::vector<double> TargetStatistics(const json& metrics, const VectorFitSpec& spec,
                                     const std::string& origin) {
  if (!spec.per_entry) return {Statistic(metrics, spec.statistic, origin)};
  const json* node = FindPath(metrics, spec.statistic);
  if (!node)
    throw InputError(origin + ": no figure '" + spec.statistic + "' in the run's metrics.json");
  std::vector<double> out;
  if (node->is_array())
    for (const json& v : *node)
      if (v.is_number()) out.push_back(v.get<double>());
  if (!node->is_array() || out.size() != node->size())
    throw InputError(origin + ": '" + spec.statistic +
                     "' in metrics.json is not an array of numbers");
  if (out.size() != spec.target.size())
    throw InputError(origin + ": --target: " + std::to_string(spec.target.size()) +
                     " values given for the " + std::to_string(out.size()) + " entries of '" +
                     spec.statistic + "'");
  return out;
}

void CheckDetermined(const Scenario& base, const VectorFitSpec& spec) {
  if (spec.unknowns.size() > spec.target.size())
    throw InputError(base.file + ": --parameter: " + std::to_string(spec.unknowns.size()) +
                     " unknowns for " + std::to_string(spec.target.size()) +
                     " targets; expected at most as many unknowns as targets (more would not be "
                     "determined by the targets)");
}

VectorFitResult FitVector(const Scenario& base, const VectorFitSpec& spec,
                          const std::function<void()>& bracketed) {
  ARMBENCH_DEMAND(spec.low > 0 && spec.high > spec.low && spec.seeds >= 1 &&
                  !spec.unknowns.empty());
  CheckDetermined(base, spec);
  VectorFitResult r;
  r.seeds.resize(spec.seeds);
  // Every seed's bracket first, so bad input is one line before any progress line.
  ParallelFor(r.seeds.size(), spec.jobs,
              [&](size_t k) { r.seeds[k] = BracketVectorSeed(base, spec, spec.first_seed + k); });
  if (bracketed) bracketed();
  ParallelFor(r.seeds.size(), spec.jobs,
              [&](size_t k) { SolveVectorSeed(base, spec, r.seeds[k]); });
  const size_t u = spec.unknowns.size();
  r.sensitivity = Eigen::MatrixXd::Zero(spec.target.size(), u);
  for (const VectorSeedFit& f : r.seeds)
    if (f.sensitivity.size() == r.sensitivity.size()) r.sensitivity += f.sensitivity / spec.seeds;
  for (size_t k = 0; k < u; ++k) {
    std::vector<double> logs;
    for (const VectorSeedFit& f : r.seeds) logs.push_back(std::log(f.value[k]));
    r.log_mean.push_back(stats::MeanInterval(logs));
    r.log_prediction.push_back(stats::PredictionInterval(logs));
    r.value.push_back(std::exp(r.log_mean.back().estimate));
  }
  return r;
}

json VectorFitResult::ToJson(const VectorFitSpec& spec) const {
  auto exp_interval = [](const stats::Interval& i) {
    return i.defined ? json{std::exp(i.low), std::exp(i.high)} : json(nullptr);
  };
  json j;
  json params = json::array();
  for (size_t k = 0; k < value.size(); ++k) {
    // Seeds whose fit ended within 1 % of the bracket's log width of one of its ends.
    const double near = 0.01 * std::log(spec.high / spec.low);
    int at_end = 0;
    for (const VectorSeedFit& f : seeds)
      at_end += std::log(f.value[k] / spec.low) < near || std::log(spec.high / f.value[k]) < near;
    params.push_back({{"unknown", spec.unknowns[k].Name()},
                      {"value", value[k]},
                      {"ci95", exp_interval(log_mean[k])},
                      {"prediction95", exp_interval(log_prediction[k])},
                      {"seeds_at_bracket_end", at_end}});
  }
  j["parameters"] = params;
  json targets = json::array();
  for (size_t i = 0; i < spec.target.size(); ++i) {
    std::vector<double> rel;
    for (const VectorSeedFit& f : seeds) rel.push_back(f.statistic[i] / spec.target[i] - 1);
    const stats::Interval m = stats::MeanInterval(rel);
    targets.push_back(
        {{"target", spec.target[i]},
         {"relative_residual_mean", m.estimate},
         {"relative_residual_ci95", m.defined ? json{m.low, m.high} : json(nullptr)}});
  }
  j["targets"] = targets;
  j["degrees_of_freedom"] = {{"unknowns", value.size()},
                             {"targets", spec.target.size()},
                             {"residual", spec.target.size() - value.size()}};
  json sens = json::array();
  for (Eigen::Index i = 0; i < sensitivity.rows(); ++i) {
    std::vector<double> row(sensitivity.cols());
    for (Eigen::Index k = 0; k < sensitivity.cols(); ++k) row[k] = sensitivity(i, k);
    sens.push_back(row);
  }
  j["sensitivity"] = sens;
  j["rule"] =
      "one Levenberg-Marquardt fit per seed of log(statistic_i / target_i) over log(parameters) "
      "(forward-difference Jacobian, step log_step); value = geometric mean of the per-seed fits; "
      "ci95 = Student-t 95% interval of mean(log fit), exponentiated; prediction95 = where one "
      "more seed's fit falls; sensitivity[i][j] = d log statistic_i / d log parameter_j, mean "
      "over seeds of each fit's last Jacobian; relative residual = statistic / target - 1 at "
      "each seed's fit";
  j["log_step"] = spec.log_step;
  json per = json::array();
  for (const VectorSeedFit& f : seeds)
    per.push_back(
        {{"seed", f.seed},
         {"value", JsonArray(f.value)},
         {"statistic", JsonArray(f.statistic)},
         {"statistic_every_parameter_at_bracket", {JsonArray(f.at_low), JsonArray(f.at_high)}},
         {"runs", f.runs},
         {"solver_status", StatusText(f.status)}});
  j["per_seed"] = per;
  return j;
}

}  // namespace armbench::calibration
