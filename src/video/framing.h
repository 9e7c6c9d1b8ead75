// SPDX-License-Identifier: MIT
// The arithmetic of framing balls with a free camera of one fixed view direction: which camera
// positions see them whole (linear inequalities), the closest centred one, and how much of the
// view's height they then fill. Shared by the still camera (camera.h) and the following
// cameras of a clip (follow_camera.h).
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "video/camera.h"

namespace armbench::video {

// The camera's axes for one view direction, and the half-width and half-height of the filled
// view (tan of the half angles times kFramingFill).
struct View {
  double right[3], up[3], forward[3];
  double tan_x, tan_y;
  double grow_x, grow_y;  // sqrt(1 + tan^2): a ball's radius as seen against the frustum plane
};

View ViewOf(double fovy_deg, double aspect, double azimuth, double elevation);

// A camera position in the view's frame: (right, up, forward) coordinates [m].
struct ViewPoint {
  double px = 0, py = 0, pz = 0;
};

// What a camera position must satisfy to see a set of balls, per axis (t = tan):
// x - px + r' <= t (z - pz) and px - x + r' <= t (z - pz) for every ball. With
// lo = max(x + r' - t z), hi = min(x - r' + t z) they read lo + t pz <= px <= hi - t pz. The
// extent of a union of sets is the max of the lo's and the min of the hi's.
struct Extent {
  double lo_x = -1e300, hi_x = 1e300, lo_y = -1e300, hi_y = 1e300;
  double sum_z = 0;  // for the balls' mean depth coordinate
  long n = 0;
  void Merge(const Extent& e);
  double MeanDepth() const { return n ? sum_z / n : 0; }
};

Extent ExtentOf(const View& v, const std::vector<Sphere>& balls);

// The closest camera that sees every ball of the extent: feasible iff pz <= (hi - lo) / (2 t)
// on both axes, and px = (lo + hi) / 2 centres the projection.
ViewPoint TightestOf(const View& v, const Extent& e);

// The largest pz (the closest camera) at lateral position (px, py) that sees every ball of
// the extent: min((px - lo) / t, (hi - px) / t) over both axes. Any pz below it sees them too.
double DeepestSeeing(const View& v, const Extent& e, double px, double py);

// The free camera at p looking along v, with its lookat point at depth lookat_z (MuJoCo places
// the camera at lookat - distance * forward; only the position and direction change the image).
mjvCamera CameraAt(const View& v, const ViewPoint& p, double lookat_z, double azimuth,
                   double elevation);

// Fraction of the view's height the balls span, seen from the camera at p.
double HeightFraction(const View& v, const ViewPoint& p, const std::vector<Sphere>& balls);

}  // namespace armbench::video
