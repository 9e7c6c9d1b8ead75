// Cameras for clips: a free camera that frames the whole arm over the recorded motion, or a
// named MJCF camera.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace armbench::video {

// Axis-aligned box of world points.
struct Bounds {
  double lo[3] = {1e300, 1e300, 1e300};
  double hi[3] = {-1e300, -1e300, -1e300};
  bool empty() const { return lo[0] > hi[0]; }
  void Add(const double p[3], double radius);
  void Add(const Bounds& other);
};

// Bounds of the arm in the pose held by d (after mj_kinematics): body origins and every geom's
// bounding sphere except planes and height fields (the floor would dominate the framing).
Bounds ArmBounds(const mjModel* m, const mjData* d);

// View direction of the default camera: from the front-right, slightly above the arm.
constexpr double kFreeCameraAzimuth = 215;    // [deg], MuJoCo convention
constexpr double kFreeCameraElevation = -20;  // [deg], negative looks down

// Free camera looking at the centre of `box` from (azimuth, elevation) at the smallest distance
// at which all 8 corners of the box fit in a viewport of this aspect ratio (width / height)
// with vertical field of view fovy_deg, plus a 10 % margin.
mjvCamera FramingCamera(const Bounds& box, double fovy_deg, double aspect,
                        double azimuth = kFreeCameraAzimuth,
                        double elevation = kFreeCameraElevation);

// mjCAMERA_FIXED camera for the named MJCF camera; the name must exist (ValidateClipOptions).
mjvCamera NamedCamera(const mjModel* m, const std::string& name);

// "front, side" or "" for a model without cameras.
std::string CameraNames(const mjModel* m);

}  // namespace armbench::video
