// SPDX-License-Identifier: MIT
// The optional plot strip under a tile's 3D view (ClipOptions::strip): one signal of the track
// over the clip's time range in the run's colours (figures/palette.h), with a cursor at the
// frame's time, drawn with MuJoCo's own mjr_figure. The lines are laid out once; a frame only
// moves the cursor.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>

#include "video/clip.h"

namespace armbench::video {

class PlotStrip {
 public:
  // Frames [first, last] of `track` (those the clip shows). Controller runs (an "e ..."
  // column): kError = each joint's tracking error [rad], kTorque = each joint's torque over
  // its tau_max (lines at +-1: beyond them the joint exceeds its limit), in the controller's
  // colour. Observer runs: kError = each observer's RMS over joints of (estimate - truth)
  // [N m] in the observer's colour, kTorque = each joint's true torque [N m].
  PlotStrip(const Track& track, StripKind kind, int first, int last);
  // Draws into `box` with the cursor at time t. No allocation.
  void Draw(mjrRect box, double t, const mjrContext* con);

 private:
  std::unique_ptr<mjvFigure> figure_;  // ~1 MB: mjMAXLINE lines of mjMAXLINEPNT points
};

// Height [px] of the strip in a tile this tall.
int StripHeight(int tile_height);

}  // namespace armbench::video
