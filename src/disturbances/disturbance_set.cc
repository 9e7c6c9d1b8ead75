// SPDX-License-Identifier: MIT
#include "disturbances/disturbance_set.h"

#include <algorithm>
#include <random>

#include "core/error.h"
#include "scenario/scenario.h"

namespace armbench {
namespace {

// Uniform in [0, 1) from the top 53 bits: the same numbers on every platform (unlike
// std::uniform_real_distribution, whose algorithm the standard leaves open).
double Uniform(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

// impacts: one onset per equal slot of [from, to], uniform in the part of the slot the impact
// fits in; joint uniform over `joints`; |peak| uniform in [amplitude_min, amplitude]; sign +-.
// Default seed: the scenario's seed mixed with the entry's index, so replicates differ.
void DrawImpacts(const DisturbanceConfig& c, size_t index, std::uint64_t scenario_seed,
                 std::vector<std::pair<int, TimeProfile>>* out) {
  const std::uint64_t seed =
      c.seed ? *c.seed : (scenario_seed * 0x9E3779B97F4A7C15ull) ^ (0xC011151011ull + index);
  std::mt19937_64 g(seed);
  const double slot = (c.to - c.from) / c.count;
  for (int k = 0; k < c.count; ++k) {
    TimeProfile p;
    p.shape = PulseShape::kHalfSine;
    p.duration = c.profile.duration;
    p.start = c.from + k * slot + Uniform(g) * (slot - p.duration);
    const int joint = c.joints[std::min<size_t>(c.joints.size() - 1,
                                                static_cast<size_t>(Uniform(g) * c.joints.size()))];
    const double mag = c.amplitude_min + Uniform(g) * (c.profile.amplitude - c.amplitude_min);
    p.amplitude = Uniform(g) < 0.5 ? -mag : mag;
    out->push_back({joint, p});
  }
}

bool IsContactRow(int type) {
  return type == mjCNSTR_CONTACT_FRICTIONLESS || type == mjCNSTR_CONTACT_PYRAMIDAL ||
         type == mjCNSTR_CONTACT_ELLIPTIC;
}

}  // namespace

DisturbanceSet DisturbanceSet::Build(const Scenario& s, const mjModel* m) {
  DisturbanceSet set;
  const double end = s.steps * s.timestep;
  for (size_t i = 0; i < s.disturbances.size(); ++i) {
    const DisturbanceConfig& c = s.disturbances[i];
    switch (c.kind) {
      case DisturbanceKind::kJointTorque: {
        const int dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, c.joint.c_str())];
        set.joint_events_.push_back({dof, c.profile});
        set.windows_.push_back({c.profile.start, c.profile.End(end), dof, c.path});
        break;
      }
      case DisturbanceKind::kWrench: {
        Wrench w;
        w.site = c.site.empty() ? -1 : mj_name2id(m, mjOBJ_SITE, c.site.c_str());
        w.body = w.site >= 0 ? m->site_bodyid[w.site] : mj_name2id(m, mjOBJ_BODY, c.body.c_str());
        ARMBENCH_DEMAND(w.body > 0);
        w.force = {}, w.torque = {};  // not given: 0
        std::copy(c.force.begin(), c.force.end(), w.force.begin());
        std::copy(c.torque.begin(), c.torque.end(), w.torque.begin());
        w.p = c.profile;
        set.wrenches_.push_back(w);
        if (std::find(set.wrench_bodies_.begin(), set.wrench_bodies_.end(), w.body) ==
            set.wrench_bodies_.end())
          set.wrench_bodies_.push_back(w.body);
        set.windows_.push_back({c.profile.start, c.profile.End(end), -1, c.path});
        break;
      }
      case DisturbanceKind::kImpacts: {
        std::vector<std::pair<int, TimeProfile>> drawn;
        DrawImpacts(c, i, s.seed, &drawn);
        for (size_t k = 0; k < drawn.size(); ++k) {
          set.joint_events_.push_back({drawn[k].first, drawn[k].second});
          set.windows_.push_back({drawn[k].second.start, drawn[k].second.End(end), drawn[k].first,
                                  c.path + "." + std::to_string(k + 1)});
        }
        break;
      }
      case DisturbanceKind::kObstacle: {
        const int g = mj_name2id(m, mjOBJ_GEOM, c.obstacle.name.c_str());
        ARMBENCH_DEMAND(g >= 0);
        set.obstacle_geoms_.push_back(g);
        break;
      }
    }
  }
  std::stable_sort(set.windows_.begin(), set.windows_.end(),
                   [](const EventWindow& a, const EventWindow& b) { return a.onset < b.onset; });
  return set;
}

void DisturbanceSet::Apply(double t, const mjModel* m, mjData* d, double* applied) const {
  const int nv = m->nv;
  for (int j = 0; j < nv; ++j) applied[j] = 0;
  for (const JointEvent& e : joint_events_) {
    const double tau = e.p.At(t);
    d->qfrc_applied[e.dof] += tau;
    applied[e.dof] += tau;
  }
  for (int b : wrench_bodies_)
    for (int k = 0; k < 6; ++k) d->xfrc_applied[6 * b + k] = 0;
  for (const Wrench& w : wrenches_) {
    const double a = w.p.At(t);
    if (a == 0) continue;
    mjtNum f[3], tq[3], point[3];
    for (int k = 0; k < 3; ++k) f[k] = a * w.force[k], tq[k] = a * w.torque[k];
    const mjtNum* at = w.site >= 0 ? d->site_xpos + 3 * w.site : d->xipos + 3 * w.body;
    for (int k = 0; k < 3; ++k) point[k] = at[k];
    // xfrc_applied acts at the body's centre of mass: move the force from the site there.
    mjtNum arm[3], moment[3];
    for (int k = 0; k < 3; ++k) arm[k] = point[k] - d->xipos[3 * w.body + k];
    mju_cross(moment, arm, f);
    for (int k = 0; k < 3; ++k) {
      d->xfrc_applied[6 * w.body + k] += f[k];
      d->xfrc_applied[6 * w.body + 3 + k] += tq[k] + moment[k];
    }
    mj_applyFT(m, d, f, tq, point, w.body, applied);  // J^T of the wrench: adds into applied
  }
}

bool DisturbanceSet::AddContactTorque(const mjModel* m, const mjData* d, double* out) const {
  const int nv = m->nv;
  const bool sparse = mj_isSparse(m);
  for (int i = 0; i < d->nefc; ++i) {
    if (!IsContactRow(d->efc_type[i])) continue;
    const double f = d->efc_force[i];
    if (sparse) {
      const int adr = d->efc_J_rowadr[i];
      for (int k = 0; k < d->efc_J_rownnz[i]; ++k)
        out[d->efc_J_colind[adr + k]] += d->efc_J[adr + k] * f;
    } else {
      for (int j = 0; j < nv; ++j) out[j] += d->efc_J[i * nv + j] * f;
    }
  }
  for (int c = 0; c < d->ncon; ++c)
    if (d->contact[c].efc_address >= 0) return true;
  return false;
}

}  // namespace armbench
