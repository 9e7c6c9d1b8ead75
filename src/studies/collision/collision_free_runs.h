// SPDX-License-Identifier: MIT
// The collision-free runs a collision scoring rests on: the scored run's scenario with its
// disturbances removed (the same arm, trajectory, sensor and observers), each with a seed of its
// own, never a scored one (CollisionFreeSeed). Calibration runs set each observer's thresholds
// per joint (detection.quantile of |estimate|, or detection.spread x its RMS, from metrics.from
// on); test runs, scored with those thresholds, give the false alarms: every disjoint block of
// `block_rows` rows (an event's length) is one collision-free trial, and its score (the largest
// max_j |estimate_j| / threshold_j over the block) says at which threshold scale it would alarm.
#pragma once

#include <cstdint>
#include <vector>

#include "runner/run_view.h"

namespace armbench {

// How many collision-free runs, how long, and the rules the scoring reads (the scenario's
// detection section; defaults where it does not say).
struct CollisionPlan {
  int calibration_runs = 2;
  double calibration_duration = 0;  // [s] each; 0 = the scenario's duration
  int test_runs = 3;
  double test_duration = 0;   // [s] each; 0 = the scenario's duration
  double spread = 0;          // > 0: threshold = spread x RMS instead of the quantile
  double act_fraction = 0.1;  // an event acts on joint j: own peak |tau_ext_j| >= this x largest
};
CollisionPlan PlanOf(const Scenario& s);

struct CollisionFreeRuns {
  std::vector<std::uint64_t> calibration_seeds, test_seeds;
  double calibration_s = 0, test_s = 0;  // collision-free time scored in each kind of run [s]
  // Per observer (the run's order): thresholds per joint [N m] (NaN: the observer diverged or
  // its estimate is identically zero), the test blocks' scores, and the alarm onsets (rising
  // edges of max_j |estimate_j| > threshold_j) over the test runs.
  std::vector<std::vector<double>> threshold;
  std::vector<std::vector<double>> block_score;
  std::vector<long> alarm_onsets;
  long block_rows = 0;
};

// Role 1: calibration, 2: test. A seed in [2^52, 2^53) (every seed a scenario may hold is below
// 2^53), derived from the scored seed by splitmix64 (runner/initial_perturbation.h): distinct per
// (seed, role, index) and, unless the scored seed itself lies in [2^52, 2^53), never a scored run's
// seed.
std::uint64_t CollisionFreeSeed(std::uint64_t scored_seed, int role, int index);

// Runs the calibration runs, then the test runs (none when detection.test_runs = 0; none of the
// calibration runs with a fixed detection.threshold). Throws RunFailed when one diverges.
CollisionFreeRuns RunCollisionFree(const RunView& run, long block_rows);

// The thresholds from calibration samples |estimate_j| of one observer (per joint, in rows
// order): the quantile (the order statistic ceil(q N), as numpy's "higher"), or spread x RMS.
double ThresholdFromSamples(std::vector<double> abs_samples, double quantile, double spread);

}  // namespace armbench
