// SPDX-License-Identifier: MIT
// The one process-wide piece of mutable state: MuJoCo's mjcb_control pointer. It is set once
// to a trampoline that forwards to the run active on the calling thread (a thread_local
// pointer), so runs on different threads step in parallel, each with its own mjData.
// mjcb_control is also called inside mj_loadXML and any mj_forward; with no active run on the
// thread the trampoline does nothing.
#pragma once

#include <mujoco/mujoco.h>

namespace armbench {

class ControlHook {
 public:
  virtual ~ControlHook() = default;
  virtual void OnControl(const mjModel* m, mjData* d) = 0;
};

// Makes `hook` the active run of this thread for the scope's lifetime; installs the
// trampoline on first use. Scopes do not nest.
class ActiveControlScope {
 public:
  explicit ActiveControlScope(ControlHook* hook);
  ~ActiveControlScope();
  ActiveControlScope(const ActiveControlScope&) = delete;
  ActiveControlScope& operator=(const ActiveControlScope&) = delete;
};

}  // namespace armbench
