// SPDX-License-Identifier: MIT
// Study inputs sized to an arm from its model (model/arm_envelope.h), as the absolute numbers
// `armbench init` writes through the studies' starting scenarios (StudyInfo::init): ordinary
// scenario fields a user can read and tune.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "model/arm_envelope.h"

namespace armbench {

// What a study's starting scenario is sized from: the arm, and the user's choices.
struct InitArm {
  std::string stem;  // the model file's stem: the scenario is named <stem>_<choice>
  ArmLayout layout;
  ArmEnvelope envelope;
  double speed_limit;  // [rad/s], peak joint speed of an excitation trajectory
};

// A gain per joint proportional to its torque limit (`fallback` where the model has none),
// rounded to 3 significant digits.
nlohmann::json GainsFromLimits(const Eigen::VectorXd& tau_max, double per_n_m, double fallback);

// The observer study's excitation (references/excitation_terms.h): a quarter of each joint's
// half-range, base frequency 0.1 Hz, peak joint speed at most speed_limit.
nlohmann::json ExcitationReference(const ArmEnvelope& env, double speed_limit);

// The controller study's setpoint: from the centre to centre + a quarter of each half-range,
// alternating sign joint to joint.
nlohmann::json SetpointReference(const ArmEnvelope& env);

// The excursion of both, as a fraction of the half-range.
constexpr double kInitExcursion = 0.25;

}  // namespace armbench
