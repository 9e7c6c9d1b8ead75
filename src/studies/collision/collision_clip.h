// The clip of a run with disturbances: the overlay table shows tau_ext and each observer's
// external-torque estimate (runner.cc), and here one observer's column is marked: its values
// turn red while above its alarm threshold (the video's limit marking), and the subtitle names
// the first detection instant. The obstacle is part of the model, so it is drawn anyway.
#pragma once

#include <nlohmann/json.hpp>

#include "video/clip.h"

namespace armbench {

// `collision`: metrics.json's "collision". Marks the first observer that declares a residual
// (else the first observer).
void MarkDetections(const nlohmann::json& collision, video::Track& track);

}  // namespace armbench
