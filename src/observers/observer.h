// SPDX-License-Identifier: MIT
// The torque-observer plugin interface. An observer sees the measured joint angles and the
// torque the actuators applied over the last control period, after clamping at their limits
// (as a real drive knows from its current loop), never the true velocity or the true joint
// torque (which includes friction and contact). Called exactly once per control tick.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "plugins/plugin_setup.h"
#include "plugins/update_status.h"

namespace armbench {

struct ObserverInput {
  double t = 0;                             // time of this tick [s]
  const Eigen::VectorXd* q_meas = nullptr;  // measured joint angles [rad]
  // Actuator torque applied over the last period, after clamping at the limits [N m].
  const Eigen::VectorXd* tau_applied = nullptr;
};

class Observer {
 public:
  virtual ~Observer() = default;
  // Called once before the first tick with the first measurement. May allocate.
  virtual void Reset(const Eigen::VectorXd& q_meas0) = 0;
  // One sample: advance the observer by one control period. Real-time safe: no allocation,
  // no throw, no I/O. A Failed status stops the run after this step.
  virtual UpdateStatus Update(const ObserverInput& in) = 0;
  // Current estimates (size n): joint torque tau_hat [N m] and joint velocity qd_hat [rad/s].
  virtual const Eigen::VectorXd& TauHat() const = 0;
  virtual const Eigen::VectorXd& QdHat() const = 0;
  // What kind of external-torque estimate the observer produces (collision studies):
  // nullptr (the default) = a total-torque observer, whose external-torque estimate is TauHat()
  // minus the torque the drive applied over the last period (what ObserverInput::tau_cmd
  // carries); otherwise its own residual (size n), e.g. the momentum observer told tau_cmd.
  virtual const Eigen::VectorXd* ExternalTorqueResidual() const { return nullptr; }
};

struct ObserverInfo {
  const char* name;     // scenario "observers[i].kind"
  const char* summary;  // one line for `armbench list`
  // Built-ins point at functions of their own file; a loaded library's kinds capture it
  // (plugin_host/). Called at load time only, never per tick.
  std::function<std::vector<ParamSpec>()> params;
  std::function<std::unique_ptr<Observer>(PluginSetup setup, const ParamValues& params)> make;
};

}  // namespace armbench
