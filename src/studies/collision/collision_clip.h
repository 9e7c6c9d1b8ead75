// SPDX-License-Identifier: MIT
// The clip of a run with disturbances: the overlay table shows tau_ext and each observer's
// external-torque estimate (runner.cc), and here the subtitle names one observer's first alarm
// instant, and its column gets its alarm thresholds as the track's limit marking (Track::
// limit_column / limits: drawn red above the threshold where the renderer implements the
// marking; on this branch src/video/ does not draw it yet). The obstacle is part of the model,
// so it is drawn anyway.
#pragma once

#include <nlohmann/json.hpp>

#include "video/clip.h"

namespace armbench {

// `collision`: metrics.json's "collision". Marks the first observer that declares a residual
// (else the first observer).
void MarkDetections(const nlohmann::json& collision, video::Track& track);

}  // namespace armbench
