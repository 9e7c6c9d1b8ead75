// SPDX-License-Identifier: MIT
// Where each track's viewport sits in the frame.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

namespace armbench::video {

// Viewports in OpenGL pixel coordinates (origin bottom-left) for n tracks in a width x height
// frame: one row of n columns for n <= 3, else a grid of ceil(sqrt(n)) columns filled row by
// row from the top-left, a shorter last row centred (5 tracks: 3 over 2). Full rows tile the
// frame's width exactly (sizes differ by at most 1 px); no viewport is left empty.
std::vector<mjrRect> TileViewports(int n, int width, int height);

}  // namespace armbench::video
