// Table 2 at a calibrated parameter value: the baseline observer's cells (the one fitted, so
// only its mean over joints is forced to match) and the held-out observer's cells (never
// fitted: the test of the calibration) against the paper, per cell: mean over seeds, the
// per-seed 95 % prediction interval (Student t, sd sqrt(1 + 1/n): where one more replicate's
// figure falls; the paper's Table 2 is one run, so this, not the interval of the mean, is the
// interval its number is compared with), ratio ours/paper, and whether the paper's value lies
// inside the prediction interval.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"

namespace armbench::calibration {

struct HeldOutSpec {
  std::string parameter;
  double value = 0;
  int seeds = 32;
  std::uint64_t first_seed = 1;
  int jobs = 1;
};

// Observers: the scenario's pair (pair.baseline, pair.proposed). Needs the 6-joint observer
// study (the paper's numbers); fills `table` and returns the printed table. Throws InputError,
// RunFailed.
std::string HeldOutTable2(const Scenario& base, const HeldOutSpec& spec, nlohmann::json& table);

}  // namespace armbench::calibration
