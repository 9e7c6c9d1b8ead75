// SPDX-License-Identifier: MIT
// Calibration of several nuisance parameters at once: the values of scenario fields (scalars,
// or every joint's entry of a per-joint field: "sensors.position.noise_std[]") at which the
// entries of one statistic of a run (e.g. the baseline observer's per-joint RMS torque error)
// match a vector target (e.g. the paper's Table 2 row), in the least-squares sense on the
// residuals log(statistic_i / target_i).
//
// Solver: Eigen's (unsupported) LevenbergMarquardt (MINPACK's lmder) in log(parameter), each
// unknown held inside the bracket by a logistic map (an unknown that cannot reach its target
// ends near the bracket's end, and the report says so), with a
// forward-difference Jacobian of step `log_step` (a run per unknown; the step is far above the
// encoder's quantisation so the difference sees the noise level, not the rounding). Not
// Boost.Math's root finders coordinate-wise: those need every target to depend on its own
// unknown only, and a joint's observer error also moves with the other joints' angle noise
// through the inertia coupling of M(q); the fit reports the measured coupling (the
// sensitivity d log statistic_i / d log parameter_j) so a reader sees how far from separable
// the problem is. One fit per seed (each seed its own noise realisation, the same realisation
// at every trial value: common random numbers, so the finite differences are smooth); each
// parameter's fitted value is the geometric mean of its per-seed fits, with the Student-t 95 %
// interval of the mean of log(value) and the per-seed 95 % prediction interval.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "stats/summary.h"
#include "studies/observer/calibration/probe.h"

namespace armbench::calibration {

// One unknown: field `path` as one number (component -1; for a per-joint field, one value for
// every joint) or its entry for joint `component` (0-based).
struct Unknown {
  std::string path;
  int component = -1;
  std::string Name() const;  // "path" or "path[k]"
};

struct VectorFitSpec {
  std::vector<Unknown> unknowns;
  std::string statistic;       // metrics.json path
  bool per_entry = false;      // targets: the statistic's entries (else its mean, one target)
  std::vector<double> target;  // one per target
  double low = 0, high = 0;    // bracket of every unknown, 0 < low < high
  int seeds = 8;
  std::uint64_t first_seed = 1;
  int jobs = 1;
  double log_step = 0.02;    // forward-difference step in log(parameter): 2 %
  int max_evaluations = 60;  // runs of the residual per seed (Jacobian runs not counted)
};

struct VectorSeedFit {
  std::uint64_t seed = 0;
  std::vector<double> value;            // fitted parameters, one per unknown
  std::vector<double> statistic;        // the targets' statistics at `value`
  std::vector<double> at_low, at_high;  // ... with every unknown at the bracket's ends
  Eigen::MatrixXd sensitivity;          // d log statistic_i / d log parameter_j, last Jacobian
  int runs = 0;
  int status = 0;  // Eigen's LevenbergMarquardtSpace::Status
};

struct VectorFitResult {
  std::vector<VectorSeedFit> seeds;
  std::vector<double> value;                    // geometric mean of the per-seed fits
  std::vector<stats::Interval> log_mean;        // t interval of mean(log value), per unknown
  std::vector<stats::Interval> log_prediction;  // per-seed prediction interval of log(value)
  Eigen::MatrixXd sensitivity;                  // mean over seeds
  nlohmann::json ToJson(const VectorFitSpec& spec) const;
};

// The unknowns of `parameters` ("PATH": one number; "PATH[]": one per joint of a per-joint
// field). Throws InputError (one line) when a field is not numeric or not per-joint.
std::vector<Unknown> ExpandUnknowns(const Scenario& base,
                                    const std::vector<std::string>& parameters);

// The scenario settings that give the unknowns these values (a per-joint field's entries as
// one array).
Settings SettingsAt(const std::vector<Unknown>& unknowns, const std::vector<double>& values);

// Throws InputError (naming `base.file`) when there are more unknowns than targets: the fit
// would not be determined by its targets.
void CheckDetermined(const Scenario& base, const VectorFitSpec& spec);

// Throws InputError when there are more unknowns than targets, the statistic's entries do not
// match the targets, or the bracket does not contain some target for some seed (naming it and
// the statistic at both ends); RunFailed when a run diverges. Writes nothing. `bracketed` is
// called once every seed's bracket holds every target (before the least-squares fits).
VectorFitResult FitVector(const Scenario& base, const VectorFitSpec& spec,
                          const std::function<void()>& bracketed = nullptr);

// The targets' statistics of one metrics document (the entries, or the mean as one value).
// Throws InputError naming `origin` when their count is not `targets`.
std::vector<double> TargetStatistics(const nlohmann::json& metrics, const VectorFitSpec& spec,
                                     const std::string& origin);

}  // namespace armbench::calibration
