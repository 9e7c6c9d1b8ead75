// SPDX-License-Identifier: MIT
// The disturbances of one run, resolved against the plant (ids, dofs) and with random impacts
// drawn: applied at every mj_forward of the step loop and turned into the ground-truth external
// joint torque tau_ext. Everything is sized in Build; Apply and the ground-truth parts do no
// allocation (mj_applyFT uses MuJoCo's preallocated stack).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "scenario/disturbance_config.h"

namespace armbench {

struct Scenario;

// A scheduled event's window [onset, end) for the metrics; joint -1 = a Cartesian wrench (its
// joints follow from the ground truth).
struct EventWindow {
  double onset = 0, end = 0;
  int joint = -1;
  std::string source;  // "disturbances[i]" (impacts: "disturbances[i].k")
};

class DisturbanceSet {
 public:
  // Throws InputError (e.g. an obstacle overlapping the arm at t = 0 is checked by the runner).
  static DisturbanceSet Build(const Scenario& s, const mjModel* m);

  bool empty() const {
    return joint_events_.empty() && wrenches_.empty() && obstacle_geoms_.empty();
  }
  bool has_obstacle() const { return !obstacle_geoms_.empty(); }
  const std::vector<EventWindow>& windows() const { return windows_; }
  const std::vector<int>& obstacle_geoms() const { return obstacle_geoms_; }

  // At time t: adds the joint torques to d->qfrc_applied, sets d->xfrc_applied of the wrenched
  // bodies, and writes the applied part of tau_ext (joint torques + J^T of the wrenches, at the
  // current kinematics) into `applied` (size nv).
  void Apply(double t, const mjModel* m, mjData* d, double* applied) const;

  // The contact part of qfrc_constraint: sum of J_i^T f_i over the contact rows of efc (joint
  // limits and other constraints excluded), added into `out` (size nv). Returns true when any
  // contact is active (in the constraint solver) in this step.
  bool AddContactTorque(const mjModel* m, const mjData* d, double* out) const;

 private:
  struct JointEvent {
    int dof;
    TimeProfile p;
  };
  struct Wrench {
    int body, site;  // site -1: at the body's centre of mass
    std::array<double, 3> force, torque;
    TimeProfile p;
  };
  std::vector<JointEvent> joint_events_;
  std::vector<Wrench> wrenches_;
  std::vector<int> wrench_bodies_;
  std::vector<int> obstacle_geoms_;
  std::vector<EventWindow> windows_;
};

}  // namespace armbench
