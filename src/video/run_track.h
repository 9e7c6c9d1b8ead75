// SPDX-License-Identifier: MIT
// The clip track of one finished run, built from the run's view (runner/run_view.h): its
// frames are rows of the record taken every 1/fps s of simulated time, so rendering cannot
// change the run's results. One function labels every track, for `run` and `compare` alike.
#pragma once

#include <string>

#include "runner/run_view.h"
#include "video/clip.h"

namespace armbench::video {

// Tile label "<scenario>" for a single run, "<scenario> / <variant>" for a child; subtitle the
// run's own controller; overlay columns the tracking error and torque (no observers) or the
// true torque and each observer's estimate; the torque column turns red beyond the joint's
// tau_max; a set-point run gets a ghost at q_d. The track holds the plant model.
Track TrackOfRun(const RunView& run, const std::string& scenario_name, double fps);

}  // namespace armbench::video
