// SPDX-License-Identifier: MIT
// What `run` / `compare` will render, from --video/--frame/--fps/--size/--camera and the
// scenario's video.* fields, checked completely before anything runs.
#pragma once

#include <string>
#include <vector>

#include "cli/commands.h"
#include "scenario/scenario.h"
#include "video/clip.h"

namespace armbench {

struct VideoPlan {
  bool wanted = false;
  video::ClipOptions options;
  video::ClipOrigins origins;  // the option or scenario field each of size, fps, camera came from
  double still_t = 0;
  std::string still_path;
};

// Parses and range-checks the options (InputError, one line naming the option): sizes with
// std::from_chars (no overflow), fps and T finite, --video's extension .mp4/.mkv/.mov, output
// paths writable, T within every run of every scenario.
VideoPlan PlanVideo(const RunArgs& args, const std::vector<const Scenario*>& scenarios);

// The checks `run` makes for video options, on the scenario's own video.* fields with its
// model (validate).
void ValidateScenarioVideo(const Scenario& s);

}  // namespace armbench
