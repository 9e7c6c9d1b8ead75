// Load-time checks of a reference trajectory against the plant: it must be finite (angles,
// velocities, accelerations) and stay inside every limited joint's range. A reference outside
// the range would drive the arm onto its limit stop for the whole run, a result that looks
// complete but measures the stop, not the controller or the observers.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include <Eigen/Core>

#include "references/reference.h"

namespace armbench {

// Samples `reference` at the control ticks of a run of `duration` seconds (at most
// kReferenceSamples of them, evenly spread, always including t = 0 and the last tick). Throws
// InputError "<file>: reference: ..." naming the joint by name and 1-based index.
void CheckReferenceOnPlant(const Reference& reference, const mjModel* m,
                           const std::vector<std::string>& joint_names, double duration,
                           double control_period, const std::string& file);

// A joint-angle vector (setpoint-draw bounds, ...) inside the limited joints' ranges.
void CheckInsideJointRanges(const Eigen::VectorXd& q, const mjModel* m,
                            const std::vector<std::string>& joint_names, const std::string& file,
                            const std::string& path);

constexpr long kReferenceSamples = 100000;

}  // namespace armbench
