// SPDX-License-Identifier: MIT
#include "studies/observer/calibration/vector_calibration.h"

#include <cmath>
#include <cstdio>

namespace armbench::calibration {
using nlohmann::json;

namespace {

std::string IntervalText(const json& interval) {
  return interval.is_null()
             ? "(one seed: none)"
             : "[" + ReportNumber(interval[0]) + ", " + ReportNumber(interval[1]) + "]";
}

// The largest |sensitivity_ik| / |sensitivity_ii| over k != i when unknowns pair with targets
// (unknown i with target i): how far the problem is from separating joint by joint.
double LargestCouplingRatio(const Eigen::MatrixXd& sens) {
  double worst = 0;
  if (sens.rows() != sens.cols()) return NAN;
  for (Eigen::Index i = 0; i < sens.rows(); ++i)
    for (Eigen::Index k = 0; k < sens.cols(); ++k)
      if (k != i) worst = std::fmax(worst, std::fabs(sens(i, k)) / std::fabs(sens(i, i)));
  return worst;
}

// What was fitted, to what, how, and the fit itself (metrics.json of the calibration).
json CalibrationJson(const Scenario& s, const CalibrateRequest& r, const CalibrationPlan& plan,
                     const VectorFitResult& fit, double coupling) {
  const VectorFitSpec& spec = plan.vector_spec;
  json result = json::object();
  result["scenario"] = s.name;
  result["parameters"] = r.parameters;
  result["statistic"] = spec.statistic;
  result["statistic_reduction"] =
      spec.per_entry ? "each entry (joint) a target" : "mean over its entries";
  result["target"] = {{"values", spec.target}, {"source", plan.target_text}};
  result["bracket"] = json{spec.low, spec.high};
  result["method"] =
      "per seed: Eigen's LevenbergMarquardt (unsupported/NonLinearOptimization, MINPACK lmder) "
      "on residual_i = log(statistic_i / target_i) over x = log(parameters), forward-difference "
      "Jacobian; start: each target's log-log interpolation between the bracket's ends";
  result["fit"] = fit.ToJson(spec);
  result["fit"]["largest_coupling_ratio"] =
      std::isfinite(coupling) ? json(coupling) : json(nullptr);
  return result;
}

// The problem's size and bracket, and each seed's solver status.
std::string ProblemText(const CalibrateRequest& r, const CalibrationPlan& plan, const json& fj) {
  const VectorFitSpec& spec = plan.vector_spec;
  const size_t u = spec.unknowns.size(), t = spec.target.size();
  std::string names;
  for (const std::string& p : r.parameters) names += (names.empty() ? "" : ", ") + p;
  std::string text;
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "Calibration of %zu unknowns (%s) to %zu targets: %s (%s)\n"
                "bracket [%s, %s] for every unknown, log space, Levenberg-Marquardt per seed; "
                "%d seeds from %llu\n",
                u, names.c_str(), t, spec.statistic.c_str(), plan.target_text.c_str(),
                ReportNumber(spec.low).c_str(), ReportNumber(spec.high).c_str(), spec.seeds,
                static_cast<unsigned long long>(spec.first_seed));
  text += buf;
  std::snprintf(buf, sizeof(buf),
                "degrees of freedom: %zu unknowns fitted to %zu targets (%zu left); only the "
                "fitted statistic was matched: the held-out cells of Table 2 below are what "
                "the calibration is judged by\n\n",
                u, t, t - u);
  text += buf;
  text += "seed   runs  solver\n";
  for (const auto& f : fj["per_seed"]) {
    std::snprintf(buf, sizeof(buf), "%-6llu %-5d %s\n",
                  static_cast<unsigned long long>(f["seed"].get<std::uint64_t>()),
                  f["runs"].get<int>(), f["solver_status"].get<std::string>().c_str());
    text += buf;
  }
  return text;
}

// Each unknown's fitted value with its intervals, then each target's relative residual.
std::string FitText(const VectorFitSpec& spec, const json& fj) {
  std::string text =
      "\nunknown                              fitted     95% CI of it            per-seed 95% PI\n";
  char buf[512];
  for (const auto& p : fj["parameters"]) {
    const int at_end = p["seeds_at_bracket_end"];
    std::snprintf(
        buf, sizeof(buf), "%-36s %-10s %-23s %s%s\n", p["unknown"].get<std::string>().c_str(),
        ReportNumber(p["value"]).c_str(), IntervalText(p["ci95"]).c_str(),
        IntervalText(p["prediction95"]).c_str(),
        at_end ? ("   (" + std::to_string(at_end) + " seeds at a bracket end)").c_str() : "");
    text += buf;
  }
  text += "\ntarget  value       statistic / target - 1 at the per-seed fits: mean [95% CI]\n";
  for (size_t i = 0; i < spec.target.size(); ++i) {
    const json& tj = fj["targets"][i];
    const json& ci = tj["relative_residual_ci95"];
    std::snprintf(buf, sizeof(buf), "%-7zu %-11.5g %+.4f %s\n", i + 1, spec.target[i],
                  tj["relative_residual_mean"].get<double>(),
                  ci.is_null()
                      ? ""
                      : ("[" + Significant(ci[0], 3) + ", " + Significant(ci[1], 3) + "]").c_str());
    text += buf;
  }
  return text;
}

// The sensitivity matrix and how far it is from separating joint by joint.
std::string SensitivityText(const Eigen::MatrixXd& sensitivity, double coupling) {
  std::string text =
      "\nsensitivity d log statistic_i / d log parameter_k (rows: targets; mean over seeds)\n";
  char buf[512];
  for (Eigen::Index i = 0; i < sensitivity.rows(); ++i) {
    std::snprintf(buf, sizeof(buf), "  %-4ld", static_cast<long>(i + 1));
    text += buf;
    for (Eigen::Index k = 0; k < sensitivity.cols(); ++k) {
      std::snprintf(buf, sizeof(buf), " %+7.3f", sensitivity(i, k));
      text += buf;
    }
    text += "\n";
  }
  if (std::isfinite(coupling)) {
    std::snprintf(buf, sizeof(buf),
                  "largest off-diagonal / diagonal: %.3f (0 = separable joint by joint)\n",
                  coupling);
    text += buf;
  }
  return text;
}

}  // namespace

std::string RunVectorCalibration(const Scenario& s, const CalibrateRequest& r,
                                 const CalibrationPlan& plan, json& result) {
  const VectorFitSpec& spec = plan.vector_spec;
  const size_t u = spec.unknowns.size(), t = spec.target.size();
  const VectorFitResult fit = FitVector(s, spec, [&] {
    if (!r.quiet)
      std::fprintf(stderr,
                   "armbench: calibrate: fitting %zu unknowns to %zu targets on %d seeds "
                   "(brackets hold)...\n",
                   u, t, spec.seeds);
  });
  const double coupling = LargestCouplingRatio(fit.sensitivity);
  result = CalibrationJson(s, r, plan, fit, coupling);
  const json& fj = result["fit"];
  std::string text =
      ProblemText(r, plan, fj) + FitText(spec, fj) + SensitivityText(fit.sensitivity, coupling);
  std::vector<double> committed;  // the values a scenario would commit (4 digits)
  for (double v : fit.value) committed.push_back(std::stod(ReportNumber(v)));
  AppendTableAtFit(s, r, plan, SettingsAt(spec.unknowns, committed),
                   spec.per_entry ? "per joint" : "mean over joints", text, result);
  return text;
}

}  // namespace armbench::calibration
