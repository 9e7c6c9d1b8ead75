// SPDX-License-Identifier: MIT
// Load-time checks of a reference trajectory against the plant: it must be finite (angles,
// velocities, accelerations) and stay inside every limited joint's range. A reference outside
// the range would drive the arm onto its limit stop for the whole run, a result that looks
// complete but measures the stop, not the controller or the observers.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/arm_model.h"
#include "model/friction.h"
#include "references/reference.h"

namespace armbench {

// Samples `reference` at the control ticks of a run of `duration` seconds (at most
// kReferenceSamples of them, evenly spread, always including t = 0 and the last tick). Throws
// InputError "<file>: reference: ..." naming the joint by name and 1-based index.
void CheckReferenceOnPlant(const Reference& reference, const mjModel* m,
                           const std::vector<std::string>& joint_names, double duration,
                           double control_period, const std::string& file);

// The torque each motor must give to follow `reference`: inverse dynamics of the plant model on a
// scratch mjData, tau = M(q) qdd + c(q, qd) - passive(q, qd), plus the plant friction of eq. (2)
// at qd (its own torques the motors must overcome), at most kTorqueSamples instants evenly
// spread over the run. Throws InputError "<file>: reference: ..." naming the first joint whose
// need exceeds its torque limit (by name and 1-based index), the torque and the instant: a run
// on such a trajectory measures the saturation, not the observers or the controller.
void CheckReferenceTorque(const Reference& reference, const mjModel* m, const ArmLayout& layout,
                          const FrictionParams& friction, double duration, double control_period,
                          const std::string& file);

// A joint-angle vector (setpoint-draw bounds, ...) inside the limited joints' ranges.
void CheckInsideJointRanges(const Eigen::VectorXd& q, const mjModel* m,
                            const std::vector<std::string>& joint_names, const std::string& file,
                            const std::string& path);

constexpr long kReferenceSamples = 100000;
// 2000 instants of a 20 s run are 10 ms apart, 1/250 of the fastest (0.4 Hz) term's period.
constexpr long kTorqueSamples = 2000;

}  // namespace armbench
