// SPDX-License-Identifier: MIT
#include "model/contact_free.h"

namespace armbench {

bool AnyGeomPairCanCollide(const mjModel* m) {
  if (m->npair > 0) return true;
  for (int a = 0; a < m->ngeom; ++a) {
    const int type_a = m->geom_contype[a], affinity_a = m->geom_conaffinity[a];
    if (type_a == 0 && affinity_a == 0) continue;
    for (int b = a + 1; b < m->ngeom; ++b) {
      if (m->geom_bodyid[a] == m->geom_bodyid[b]) continue;  // never collide in MuJoCo
      if ((type_a & m->geom_conaffinity[b]) || (m->geom_contype[b] & affinity_a)) return true;
    }
  }
  return false;
}

bool DisableCollisionWhereNothingCollides(mjModel* m) {
  if (AnyGeomPairCanCollide(m)) return false;
  m->opt.disableflags |= mjDSBL_CONTACT;
  return true;
}

}  // namespace armbench
