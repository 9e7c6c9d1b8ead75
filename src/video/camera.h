// SPDX-License-Identifier: MIT
// Cameras for clips: the balls that outline the arm, the closest free camera that frames them
// (follow_camera.h makes one per frame that follows the arm), or a named MJCF camera.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace armbench::video {

// A ball in world coordinates [m]; the arm's outline is a set of them.
struct Sphere {
  double centre[3];
  double radius;
};

// Appends balls covering the arm in the pose held by d (after mj_kinematics): capsules as the
// two balls at their ends (what the projection of the geom actually needs), cylinders as the
// corners of an octagon around each end disc, boxes as their 8 corners, spheres as themselves,
// anything else by its bounding sphere. Planes and height fields (the floor) are left out: they
// would dominate the framing.
void AddArmSpheres(const mjModel* m, const mjData* d, std::vector<Sphere>* out);

// View direction of the default camera: from the front-right, slightly above the arm.
constexpr double kFreeCameraAzimuth = 215;    // [deg], MuJoCo convention
constexpr double kFreeCameraElevation = -20;  // [deg], negative looks down
// The framed balls fill this fraction of the half-width and half-height (the rest is margin).
constexpr double kFramingFill = 0.92;

// Free camera looking from (azimuth, elevation) at the balls, at the position closest to them
// from which every ball fits in a viewport of this aspect ratio (width / height) with vertical
// field of view fovy_deg, their projection centred. In the camera's (right, up, forward) frame
// a ball (x, y, z, r) is inside the frustum of a camera at (px, py, pz) iff
// |x - px| + r' <= t_x (z - pz), r' = r sqrt(1 + t_x^2), same for y: linear in (px, py, pz),
// so the closest camera (largest pz) and its centring (px, py) have a closed form.
mjvCamera FramingCamera(const std::vector<Sphere>& balls, double fovy_deg, double aspect,
                        double azimuth = kFreeCameraAzimuth,
                        double elevation = kFreeCameraElevation);

// mjCAMERA_FIXED camera for the named MJCF camera; the name must exist (ValidateClipOptions).
mjvCamera NamedCamera(const mjModel* m, const std::string& name);

// "front, side" or "" for a model without cameras.
std::string CameraNames(const mjModel* m);

}  // namespace armbench::video
