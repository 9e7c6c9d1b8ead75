// SPDX-License-Identifier: MIT
// The controller plugin interface. A controller sees only what a real drive sees: the measured
// joint angles (never the true velocity), the reference, and the time. It is called exactly
// once per control tick by the engine; its output is held until the next tick.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "plugins/plugin_setup.h"
#include "plugins/update_status.h"

namespace armbench {

struct ControlInput {
  double t = 0;                              // time of this tick [s]
  const Eigen::VectorXd* q_meas = nullptr;   // measured joint angles [rad]
  const Eigen::VectorXd* q_ref = nullptr;    // reference angle q_d [rad]
  const Eigen::VectorXd* qd_ref = nullptr;   // reference velocity [rad/s]
  const Eigen::VectorXd* qdd_ref = nullptr;  // reference acceleration [rad/s^2]
};

class Controller {
 public:
  virtual ~Controller() = default;
  // Called once before the first tick with the first measurement. May allocate.
  virtual void Reset(const Eigen::VectorXd& q_meas0) = 0;
  // One control tick: write the commanded joint torque. Real-time safe: no allocation, no
  // throw, no I/O. tau has size n. A Failed status stops the run after this step (the torque
  // written is still applied for it).
  virtual UpdateStatus Update(const ControlInput& in, Eigen::Ref<Eigen::VectorXd> tau) = 0;
  // Extra per-joint signals logged as columns "<name><j>" (e.g. "v", "eps", "E"). Fixed at
  // construction; Signal(k) returns the current value of signal k (size n).
  virtual std::vector<std::string> SignalNames() const { return {}; }
  virtual const Eigen::VectorXd& Signal(int k) const;
  // The bound on |tau_i| the law guarantees a priori, whatever the state, given the plant's
  // gravity bounds kappa_g (eq. (8)); nullopt when it has none (e.g. a linear law).
  virtual std::optional<Eigen::VectorXd> TorqueBound(const Eigen::VectorXd& kappa_g) const {
    (void)kappa_g;
    return std::nullopt;
  }
};

struct ControllerInfo {
  const char* name;     // scenario "controller.kind"
  const char* summary;  // one line for `armbench list`
  // Built-ins point at functions of their own file; a loaded library's kinds capture it
  // (plugin_host/). Called at load time only, never per tick.
  std::function<std::vector<ParamSpec>()> params;
  std::function<std::unique_ptr<Controller>(PluginSetup setup, const ParamValues& params)> make;
};

}  // namespace armbench
