// SPDX-License-Identifier: MIT
#include "model/arm_report.h"

#include <cmath>
#include <cstdio>
#include <map>

#include "model/arm_model.h"
#include "model/rigid_body_evaluator.h"
#include "model/serial_chain_dynamics.h"

namespace armbench {
namespace {

std::string BodyName(const mjModel* m, int b) {
  const char* n = mj_id2name(m, mjOBJ_BODY, b);
  return n ? std::string("'") + n + "'" : "body " + std::to_string(b);
}

// The jointed body that moves body b (itself, or its nearest jointed ancestor; 0 = world).
int LinkOf(const mjModel* m, int b) {
  while (b > 0 && m->body_jntnum[b] == 0) b = m->body_parentid[b];
  return b;
}

std::string Fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, v);
  return buf;
}

double TorqueLimitOf(const mjModel* m, int j) {
  double lim = INFINITY;
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_JOINT || m->actuator_trnid[2 * a] != j) continue;
    const double g = std::fabs(m->actuator_gear[6 * a]);
    if (m->actuator_ctrllimited[a] && m->actuator_biastype[a] == mjBIAS_NONE)
      lim = std::min(lim, g * std::min(std::fabs(m->actuator_ctrlrange[2 * a]),
                                       std::fabs(m->actuator_ctrlrange[2 * a + 1])));
    if (m->actuator_forcelimited[a])
      lim = std::min(lim, g * std::min(std::fabs(m->actuator_forcerange[2 * a]),
                                       std::fabs(m->actuator_forcerange[2 * a + 1])));
  }
  return lim;
}

}  // namespace

std::vector<std::string> DescribeChain(const mjModel* m) {
  std::vector<double> link_mass(m->nbody, 0.0);
  for (int b = 1; b < m->nbody; ++b) link_mass[LinkOf(m, b)] += m->body_mass[b];
  std::vector<std::string> out;
  static const char* kTypes[] = {"free", "ball", "slide", "hinge"};
  for (int j = 0; j < m->njnt; ++j) {
    const int b = m->jnt_bodyid[j];
    const double* ax = m->jnt_axis + 3 * j;
    const bool angular = m->jnt_type[j] == mjJNT_HINGE;
    std::string line = JointLabel(m, j) + ": " + kTypes[m->jnt_type[j]] + ", axis (" +
                       Fmt("%g", ax[0]) + " " + Fmt("%g", ax[1]) + " " + Fmt("%g", ax[2]) +
                       ") in body " + BodyName(m, b) + ", range ";
    line += m->jnt_limited[j]
                ? "[" + Fmt("%.6g", m->jnt_range[2 * j]) + ", " +
                      Fmt("%.6g", m->jnt_range[2 * j + 1]) + "] " + (angular ? "rad" : "m")
                : std::string("unlimited");
    const double lim = TorqueLimitOf(m, j);
    line += ", |tau| <= " + (std::isfinite(lim) ? Fmt("%g", lim) + (angular ? " N m" : " N")
                                                : std::string("unlimited"));
    if (m->body_jntnum[b] > 0 && m->body_jntadr[b] == j)
      line += ", link mass " + Fmt("%.4g", link_mass[b]) + " kg";
    out.push_back(line);
  }
  double moving = 0;
  for (int b = 1; b < m->nbody; ++b) moving += LinkOf(m, b) > 0 ? m->body_mass[b] : 0.0;
  out.push_back("moving mass " + Fmt("%.4g", moving) + " kg; fixed base " +
                Fmt("%.4g", link_mass[0]) + " kg (welded to the world, no dynamics)");
  return out;
}

std::string DescribeBackend(const mjModel* m) {
  if (PreferredBackend(m) == RigidBodyBackend::kSerialChain)
    return "serial-chain recursions (one hinge per body, bodies in a chain)";
  return "MuJoCo's own stages (mj_crb, mj_rne); the serial-chain recursions need one hinge per "
         "body and no bodies without a joint (" +
         std::to_string(m->nbody - 1) + " bodies, " + std::to_string(m->njnt) + " joints)";
}

std::vector<std::string> CollidablePairs(const mjModel* m) {
  std::map<std::pair<int, int>, int> pairs;  // (body1, body2) -> geom pairs
  const bool filter_parent = !(m->opt.disableflags & mjDSBL_FILTERPARENT);
  for (int g1 = 0; g1 < m->ngeom; ++g1)
    for (int g2 = g1 + 1; g2 < m->ngeom; ++g2) {
      if (!((m->geom_contype[g1] & m->geom_conaffinity[g2]) ||
            (m->geom_contype[g2] & m->geom_conaffinity[g1])))
        continue;
      int b1 = m->geom_bodyid[g1], b2 = m->geom_bodyid[g2];
      const int w1 = m->body_weldid[b1], w2 = m->body_weldid[b2];
      if (w1 == w2) continue;  // one rigid body (world included)
      if (filter_parent && w1 != 0 && w2 != 0 &&
          (m->body_weldid[m->body_parentid[w1]] == w2 ||
           m->body_weldid[m->body_parentid[w2]] == w1))
        continue;
      if (b1 > b2) std::swap(b1, b2);
      const int signature = (b1 << 16) + b2;
      bool excluded = false;
      for (int e = 0; e < m->nexclude; ++e) excluded |= m->exclude_signature[e] == signature;
      if (!excluded) ++pairs[{b1, b2}];
    }
  std::vector<std::string> out;
  for (const auto& [bodies, count] : pairs)
    out.push_back(BodyName(m, bodies.first) + " - " + BodyName(m, bodies.second) + ": " +
                  std::to_string(count) + " geom pair" + (count == 1 ? "" : "s"));
  return out;
}

}  // namespace armbench
