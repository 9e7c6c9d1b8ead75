// Study inputs sized to an arm from its model: each joint's range (its centre, or the model's
// keyframe "home" when that lies inside the range; its half-width, pi for an unlimited joint)
// and torque limit. Used by `armbench init`; the numbers it writes are ordinary scenario fields.
#pragma once

#include <mujoco/mujoco.h>

#include <nlohmann/json.hpp>

#include "model/arm_model.h"

namespace armbench {

struct ArmEnvelope {
  Eigen::VectorXd centre, half_range, tau_max;
};

ArmEnvelope EnvelopeOf(const mjModel* m, const ArmLayout& layout);

// The observer study's excitation: a 4-term Fourier series per joint (the frequencies of
// scenarios/er3_table2.json, 0.1-0.4 Hz), amplitudes halving per term and together a quarter of
// the joint's half-range, scaled down until the peak joint speed is at most speed_limit.
nlohmann::json ExcitationReference(const ArmEnvelope& env, double speed_limit);

// The controller study's setpoint: from the centre to centre + a quarter of each half-range,
// alternating sign joint to joint.
nlohmann::json SetpointReference(const ArmEnvelope& env);

}  // namespace armbench
