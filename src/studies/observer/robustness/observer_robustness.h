// SPDX-License-Identifier: MIT
// Robustness of the observer study's verdicts to the scoring choices the
// paper does not fix: where the metrics window starts (0.5 s, 2 s), the scoring lag of the
// torque estimate (0, 1, 2 steps) and whether the 50 ms after each friction torque step are
// scored (metrics.exclude_after_torque_steps). Every replicate is simulated once; its record
// is scored under each of the 12 choices (the metrics are pure functions of the record), and
// each choice gets the ensemble's three-valued verdicts (studies/observer: ObserverTable2Ensemble).
// A verdict survives when it is the same under every choice.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"
#include "studies/study_commands.h"

namespace armbench::robustness {

struct RobustnessSpec {
  int seeds = 32;
  std::uint64_t first_seed = 1;
  int jobs = 1;
};

// Throws InputError (one line) unless the scenario is a single run with both observers of its
// pair: checked before anything runs or is written.
void CheckRobustnessScenario(const Scenario& base);

// Fills `result` (choices, per-choice ledgers, per-item verdicts across choices) and returns
// the printed table. Needs the observer study (pair.baseline and pair.proposed present).
// Throws InputError, RunFailed.
std::string ObserverRobustness(const Scenario& base, const RobustnessSpec& spec,
                               nlohmann::json& result);

// `armbench robustness` on an observer-study scenario (StudyInfo::robustness): r.seeds
// replicates (default 32) from the scenario's first seed.
StudyProcedure ObserverRobustnessCommand(const Scenario& s, const RobustnessRequest& r);

}  // namespace armbench::robustness
