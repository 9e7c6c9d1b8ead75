// SPDX-License-Identifier: MIT
// What `armbench model check` prints about a compiled model: the chain (joints with axes,
// ranges, torque limits and the mass each moves), the dynamics backend the plugins will use,
// and the geom pairs that can collide.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace armbench {

// One line per joint, then the base and total mass: "joint 2 'shoulder': hinge, axis (0 1 0)
// in body 'upper_arm', range [-2.5, 2.5] rad, |tau| <= 150 N m, link mass 3.4 kg".
std::vector<std::string> DescribeChain(const mjModel* m);

// Which rigid-body backend the observers' and controllers' nominal models use, and why.
std::string DescribeBackend(const mjModel* m);

// The body pairs with geoms that can touch (contype/conaffinity, the parent filter, <exclude>),
// one line each: "'link2' - 'link4': 2 geom pairs". Empty: no contacts possible.
std::vector<std::string> CollidablePairs(const mjModel* m);

}  // namespace armbench
