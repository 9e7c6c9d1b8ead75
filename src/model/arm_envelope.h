// SPDX-License-Identifier: MIT
// Each joint's range as the studies size trajectories to it: its centre and half-width (0 and
// pi for an unlimited joint, the half-width at most pi) and its torque limit. Read once at load
// from the model; the arm-relative reference kinds (references/excitation.cc,
// references/range_setpoint.cc), `initial.range_fraction` and `armbench init` use it.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include "model/arm_model.h"

namespace armbench {

struct ArmEnvelope {
  Eigen::VectorXd centre, half_range, tau_max;
};

// Centres at the middle of each range.
ArmEnvelope RangeEnvelope(const mjModel* m, const ArmLayout& layout);

// As RangeEnvelope, but a joint's centre is the model's keyframe "home" when an excursion of
// `excursion` x the half-range around it stays inside the range (`armbench init`).
ArmEnvelope EnvelopeAroundHome(const mjModel* m, const ArmLayout& layout, double excursion);

}  // namespace armbench
