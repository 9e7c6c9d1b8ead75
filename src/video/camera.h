// Cameras for clips: a free camera that frames the arm over its recorded motion as tightly as
// the view allows, or a named MJCF camera.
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

// Elevations [deg] the motion camera chooses from: the first is the default view.
inline constexpr double kMotionCameraElevations[] = {kFreeCameraElevation, -30, -40};

// The camera of a tile: the free camera framing every pose (each a set of balls: one recorded
// frame, or the ghost) from the default azimuth, at the elevation of kMotionCameraElevations
// under which the arm spans the largest fraction of the view's height in the median pose (an
// arm that stays flat most of the clip is seen more from above). median_fraction, if given,
// receives that fraction.
mjvCamera MotionCamera(const std::vector<std::vector<Sphere>>& poses, double fovy_deg,
                       double aspect, double* median_fraction = nullptr);

// mjCAMERA_FIXED camera for the named MJCF camera; the name must exist (ValidateClipOptions).
mjvCamera NamedCamera(const mjModel* m, const std::string& name);

// "front, side" or "" for a model without cameras.
std::string CameraNames(const mjModel* m);

}  // namespace armbench::video
