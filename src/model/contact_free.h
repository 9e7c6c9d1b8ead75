// SPDX-License-Identifier: MIT
// Whether a compiled model can ever produce a contact, and switching MuJoCo's collision
// detection off where it cannot. The broadphase sorts and sweeps every geom's bounding box each
// step even when no two geoms' contype/conaffinity bits match (it filters pairs only after
// the sweep): on the papers' arms, whose geoms are all contype = conaffinity = 0, that work is
// larger than the rest of the bare step. With no candidate pair, mj_collision finds no contact
// with or without the flag, so disabling contacts changes no number.
#pragma once

#include <mujoco/mujoco.h>

namespace armbench {

// True when some pair of geoms on two different bodies has matching contact bits
// ((contype_a & conaffinity_b) | (contype_b & conaffinity_a)), or the model declares explicit
// contact pairs. Conservative: MuJoCo's parent-child and weld filters and <exclude> only remove
// candidates, so "false" means no contact is ever possible.
bool AnyGeomPairCanCollide(const mjModel* m);

// Sets mjDSBL_CONTACT on `m` when !AnyGeomPairCanCollide(m); returns whether it did.
bool DisableCollisionWhereNothingCollides(mjModel* m);

}  // namespace armbench
