// SPDX-License-Identifier: MIT
#include "core/mujoco_hooks.h"

#include <mujoco/mujoco.h>

#include <mutex>
#include <string>

namespace armbench {
namespace {

void ThrowOnError(const char* msg) { throw MuJoCoError(std::string("MuJoCo error: ") + msg); }
void IgnoreWarning(const char*) {}

}  // namespace

void InstallMujocoHooks() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = &ThrowOnError;
    mju_user_warning = &IgnoreWarning;
  });
}

}  // namespace armbench
