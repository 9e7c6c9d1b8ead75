// SPDX-License-Identifier: MIT
// The plant model with the scenario's obstacles. MuJoCo 2.2 has no model-editing API, so the
// MJCF text gets one <geom> per obstacle before its last </worldbody> and is loaded from memory
// (a model referencing other files - meshes, includes - is rejected with an obstacle). The
// arm's geoms then get contype bit 2 (conaffinity unchanged) and each obstacle conaffinity 2,
// contype 0: an obstacle touches every moving geom, while the arm's own self- and floor-contacts
// stay exactly as the MJCF declares them (models/er3.xml: none).
#pragma once

#include <Eigen/Core>

#include "model/arm_model.h"

namespace armbench {

struct Scenario;

// Without obstacles: exactly LoadMjcf(s.model, ...). Throws InputError.
MjModelPtr LoadPlantModel(const Scenario& s);

// Obstacle geom ids intersecting the arm at joint angles q (mj_kinematics + mj_collision on a
// scratch mjData): throws InputError naming the obstacle's field.
void CheckObstaclesClear(const Scenario& s, const mjModel* m, const Eigen::VectorXd& q);

}  // namespace armbench
