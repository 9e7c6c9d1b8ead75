// SPDX-License-Identifier: MIT
// MuJoCo's default error and warning handlers wait on stdin, exit the process and write
// MUJOCO_LOG.TXT into the working directory. armbench replaces them, once, before any model is
// loaded: errors become exceptions (MuJoCoError), warnings are silent here because every run
// checks d->warning[] after each step and reports them itself.
#pragma once

#include <stdexcept>

namespace armbench {

class MuJoCoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Idempotent; safe to call from several threads.
void InstallMujocoHooks();

}  // namespace armbench
