// SPDX-License-Identifier: MIT
// What a plugin's Update() reports to the engine (ros2_control's return_type, with a reason).
// A plugin that meets a state it cannot handle returns UpdateStatus::Failed("why") and the
// engine stops the run after the current step: RunFailed (exit 3) naming the time, the plugin
// and the reason. The reason is a string with static storage (a literal): reporting it
// allocates nothing, so Update() stays allocation-free on both paths.
#pragma once

namespace armbench {

class UpdateStatus {
 public:
  static UpdateStatus Ok() { return UpdateStatus(nullptr); }
  static UpdateStatus Failed(const char* why) { return UpdateStatus(why ? why : "failed"); }

  bool ok() const { return why_ == nullptr; }
  const char* why() const { return why_ ? why_ : ""; }

 private:
  explicit UpdateStatus(const char* why) : why_(why) {}
  const char* why_;
};

}  // namespace armbench
