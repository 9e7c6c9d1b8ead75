// Cameras for clips: free cameras that follow the arm through its recorded motion, framing it
// as tightly as the view allows without ever clipping it, or a named MJCF camera.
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

// Appends balls covering the arm in the pose held by d (after mj_kinematics): capsules and
// cylinders as the two balls at their ends (what the projection of the geom actually needs),
// boxes as their 8 corners, spheres as themselves, anything else by its bounding sphere.
// Planes and height fields (the floor) are left out: they would dominate the framing.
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

// Elevations [deg] the following camera chooses from: the first is the default view.
inline constexpr double kMotionCameraElevations[] = {kFreeCameraElevation, -30, -40};
// Half-width [s] of the window of frames a following camera keeps in view, and over which its
// position is smoothed: the camera eases over about 2 windows when the arm swings.
constexpr double kFollowWindow = 0.5;

// The cameras of a tile, one per frame (balls covering the arm in each frame, at `times` [s] in
// order), following the arm: the camera of frame i is a Hann-weighted mean over the frames
// within `window` s of i of the closest camera (FramingCamera) that sees every frame within
// `window` s of that frame, and the ghost. Each of those sees frame i, and the cameras that see
// a set of balls form a convex set (linear inequalities in the position), so the mean sees frame
// i too: the arm is never clipped, the camera moves smoothly (no jump when a frame enters or
// leaves a window), and a still arm is framed as tightly as FramingCamera frames it. All from
// the default azimuth, at the elevation of kMotionCameraElevations under which the arm's
// height in the 10th percentile of frames is the largest (an arm that stays flat is seen more
// from above); low_fraction, if given, receives that fraction of the view's height.
std::vector<mjvCamera> FollowCameras(const std::vector<std::vector<Sphere>>& frames,
                                     const std::vector<double>& times,
                                     const std::vector<Sphere>& ghost, double fovy_deg,
                                     double aspect, double window = kFollowWindow,
                                     double* low_fraction = nullptr);

// mjCAMERA_FIXED camera for the named MJCF camera; the name must exist (ValidateClipOptions).
mjvCamera NamedCamera(const mjModel* m, const std::string& name);

// "front, side" or "" for a model without cameras.
std::string CameraNames(const mjModel* m);

}  // namespace armbench::video
