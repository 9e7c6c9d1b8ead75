// SPDX-License-Identifier: MIT
#include "runner/control_trampoline.h"

#include <mutex>

#include "core/error.h"

namespace armbench {
namespace {

thread_local ControlHook* tl_active_hook = nullptr;

void ControlTrampoline(const mjModel* m, mjData* d) {
  if (tl_active_hook) tl_active_hook->OnControl(m, d);
}

}  // namespace

ActiveControlScope::ActiveControlScope(ControlHook* hook) {
  static std::once_flag once;
  std::call_once(once, [] { mjcb_control = &ControlTrampoline; });
  ARMBENCH_DEMAND(tl_active_hook == nullptr);
  tl_active_hook = hook;
}

ActiveControlScope::~ActiveControlScope() { tl_active_hook = nullptr; }

}  // namespace armbench
