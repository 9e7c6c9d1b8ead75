// SPDX-License-Identifier: MIT
// Table 2 at calibrated parameter values: the baseline observer's cells (its fitted row, and
// its other row, held out) and the held-out observer's cells (never fitted: the test of the
// calibration) against the paper, per cell: mean over seeds, the
// per-seed 95 % prediction interval (Student t, sd sqrt(1 + 1/n): where one more replicate's
// figure falls; the paper's Table 2 is one run, so this, not the interval of the mean, is the
// interval its number is compared with), ratio ours/paper, and whether the paper's value lies
// inside the prediction interval.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"
#include "studies/observer/calibration/probe.h"

namespace armbench::calibration {

struct HeldOutSpec {
  Settings settings;  // the fitted values
  // The statistic fitted (e.g. observers.linear.tau_error_rms): its row of the table is marked
  // fitted, `fitted_how` says how (its mean over joints, or per joint); every other row is held
  // out.
  std::string fitted_statistic;
  std::string fitted_how = "mean over joints";
  int seeds = 32;
  std::uint64_t first_seed = 1;
  int jobs = 1;
};

// Observers: the scenario's pair (pair.baseline, pair.proposed). Needs the 6-joint observer
// study (the paper's numbers); fills `table` and returns the printed table. Throws InputError,
// RunFailed.
std::string HeldOutTable2(const Scenario& base, const HeldOutSpec& spec, nlohmann::json& table);

}  // namespace armbench::calibration
