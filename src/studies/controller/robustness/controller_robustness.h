// SPDX-License-Identifier: MIT
// Robustness of the controller study's claims to the choices the paper leaves open: the
// settling band (2 %, 1 %, 5 % of the step; 1e-2, 1e-3 rad), how synchronization is measured
// (settling spread; peak, integral and band-entry time of E = T e, eq. (11); peak of the coupled
// error of eq. (12)) and at which instants C2 compares torques (peaks over the run, or at
// SOFPD+S's peak instants). Each variant (and each setpoint draw) is simulated once; its record
// is scored under every choice. A claim is scored only under the choices its rule depends on
// (C2: torques; C3, C5: band; C4, C6: band x synchronization), so each choice changes only its
// own metric; a claim survives when its verdict is the same under every one of its choices.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"
#include "studies/study_commands.h"

namespace armbench::robustness {

// Throws InputError (one line) unless the scenario has variants with an sofpd_s controller:
// checked before anything runs or is written.
void CheckControllerRobustnessScenario(const Scenario& s);

// Fills `result` (axes, per claim its verdict under each of its choices, survives) and returns
// the printed text. Single runs give point estimates; an ensemble of setpoint draws gives per
// choice the fraction of draws where the claim holds and the draws verdict of the study.
// Throws InputError.
std::string ControllerRobustness(const Scenario& s, int jobs, nlohmann::json& result);

// `armbench robustness` on a controller-study scenario (StudyInfo::robustness): its own runs
// (variants, setpoint draws), so r.seeds is bad input; a failed run fails the command.
StudyProcedure ControllerRobustnessCommand(const Scenario& s, const RobustnessRequest& r);

}  // namespace armbench::robustness
