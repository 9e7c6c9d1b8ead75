// SPDX-License-Identifier: MIT
// The cameras of one clip tile, one per frame, following that tile's own arm: each frame is
// framed from the arm's own pose in that frame (and its ghost target where that is near the
// arm), the camera never clips the arm, and it moves smoothly within stated speed limits.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "video/camera.h"

namespace armbench::video {

// Elevations [deg] a following camera chooses from, in order of preference: the first is the
// default view; higher ones see a swinging arm's height change less (a link swung up is
// foreshortened, one lying flat is not).
inline constexpr double kFollowElevations[] = {kFreeCameraElevation, -30, -40, -50, -60};
// How fast and how smoothly a camera follows: its zoom limit (the largest |d log distance / dt|
// [1/s]: 1 changes the distance by at most a factor e per second), its lateral limit (across
// the view, in distances per second), and the half-width [s] of the Hann window that smooths
// its distance (the look-ahead with which it backs off before the arm needs room costs the arm
// up to twice that at full zoom speed).
struct FollowPace {
  double zoom;
  double lateral;
  double smoothing;
};
// The paces a following camera chooses from, gentlest first. The controller study's first
// swing throws the arm from lying flat to upright and back in 0.3 s (LOPD+S in 0.1 s): keeping
// that arm at a third of its tile needs a quick zoom.
inline constexpr FollowPace kFollowPaces[] = {{1, 1, 0.15}, {1.5, 1.5, 0.1}, {2, 2, 0.1},
                                              {3, 2, 0.05}, {4, 2, 0.05},    {4, 2, 0},
                                              {6, 3, 0},    {8, 4, 0},       {10, 5, 0}};
// The fastest of them: what a following camera never exceeds.
constexpr double kFollowMaxZoom = 10, kFollowMaxLateral = 5;
// A frame's ghost target is framed with its arm when that moves the closest camera back by at
// most this factor of the arm's own distance (the ghost is near); a ghost farther off may
// leave the view rather than shrink the arm.
constexpr double kGhostNearFactor = 1.1;

struct FollowPath {
  std::vector<mjvCamera> cameras;  // one per frame, all from the same azimuth and elevation
  // What the path keeps between consecutive frames i - 1, i: |log(d_i / d_(i-1))| <= max_zoom_step
  // for the cameras' distances d, and a move across the view (in its right-up plane) of at most
  // max_lateral_step * min(d_(i-1), d_i).
  double max_zoom_step = 0;
  double max_lateral_step = 0;
  // The smallest fraction of the view's height the arm spans over the frames.
  double low_fraction = 0;
  FollowPace pace{0, 0, 0};  // the one the path keeps (of kFollowPaces)
};

// The following cameras for balls covering the arm in each frame (at `times` [s], in order and
// evenly spaced), ghost: balls covering the ghost target (empty: none). From the default
// azimuth, with the gentlest of kFollowPaces and then the first of kFollowElevations under
// which the arm spans at least min_fraction of the view's height in every frame (none: the
// largest low_fraction over all of them). Per frame the target is the closest centred camera
// of the frame's own balls, and its ghost's where near (FramingCamera); the lookat point is at
// the arm's Hann-smoothed depth. The path:
//  1. across the view: the targets' centres, Hann-smoothed, then slew-limited to the lateral
//     limit (the mean of a forward and a backward pass, so it neither lags nor leads);
//  2. the distance: at that lateral position, the least distance from which the camera sees
//     frame i (a bound per frame), in logarithms raised to the zoom limit (the smallest
//     Lipschitz envelope above the bounds), then its maximum over the window, then its Hann
//     mean over the window.
// Every value of step 2 lies above frame i's bound, so each camera sees its frame whole (at one
// lateral position, every camera farther than the closest sees what it sees); the envelope,
// the window's maximum and the mean each keep the zoom limit. A clip's first and last frames
// hold still beyond its ends. Deterministic: plain arithmetic in a fixed order.
FollowPath FollowCameras(const std::vector<std::vector<Sphere>>& frames,
                         const std::vector<double>& times, const std::vector<Sphere>& ghost,
                         double fovy_deg, double aspect, double min_fraction);

}  // namespace armbench::video
