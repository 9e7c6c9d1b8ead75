#include "video/camera.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace armbench::video {

void Bounds::Add(const double p[3], double radius) {
  for (int i = 0; i < 3; ++i) {
    lo[i] = std::min(lo[i], p[i] - radius);
    hi[i] = std::max(hi[i], p[i] + radius);
  }
}

void Bounds::Add(const Bounds& other) {
  if (other.empty()) return;
  Add(other.lo, 0);
  Add(other.hi, 0);
}

Bounds ArmBounds(const mjModel* m, const mjData* d) {
  Bounds box;
  for (int b = 1; b < m->nbody; ++b) box.Add(d->xpos + 3 * b, 0);
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] == mjGEOM_PLANE || m->geom_type[g] == mjGEOM_HFIELD) continue;
    box.Add(d->geom_xpos + 3 * g, m->geom_rbound[g]);
  }
  return box;
}

mjvCamera FramingCamera(const Bounds& box, double fovy_deg, double aspect, double azimuth,
                        double elevation) {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  cam.azimuth = azimuth;
  cam.elevation = elevation;
  if (box.empty()) return cam;

  // Camera frame as MuJoCo builds it for a free camera (mjv_updateCamera): forward from the
  // azimuth/elevation, up tilted with it, right = forward x up.
  const double kDeg = M_PI / 180;
  const double ca = std::cos(azimuth * kDeg), sa = std::sin(azimuth * kDeg);
  const double ce = std::cos(elevation * kDeg), se = std::sin(elevation * kDeg);
  const double forward[3] = {ce * ca, ce * sa, se};
  const double up[3] = {-se * ca, -se * sa, ce};
  const double right[3] = {sa, -ca, 0};

  double center[3];
  for (int i = 0; i < 3; ++i) center[i] = 0.5 * (box.lo[i] + box.hi[i]);
  const double tan_y = std::tan(0.5 * fovy_deg * kDeg);
  const double tan_x = tan_y * aspect;

  // A corner c (relative to the centre) is at depth D + c.forward from a camera at distance D;
  // it is inside the frustum if |c.right| <= depth tan_x and |c.up| <= depth tan_y.
  double distance = 0;
  for (int corner = 0; corner < 8; ++corner) {
    double c[3];
    for (int i = 0; i < 3; ++i) c[i] = ((corner >> i) & 1 ? box.hi[i] : box.lo[i]) - center[i];
    const double x = c[0] * right[0] + c[1] * right[1] + c[2] * right[2];
    const double y = c[0] * up[0] + c[1] * up[1] + c[2] * up[2];
    const double z = c[0] * forward[0] + c[1] * forward[1] + c[2] * forward[2];
    distance = std::max(distance, std::fabs(x) / tan_x - z);
    distance = std::max(distance, std::fabs(y) / tan_y - z);
  }
  mju_copy3(cam.lookat, center);
  cam.distance = 1.1 * std::max(distance, 1e-3);
  return cam;
}

mjvCamera NamedCamera(const mjModel* m, const std::string& name) {
  const int id = mj_name2id(m, mjOBJ_CAMERA, name.c_str());
  ARMBENCH_DEMAND(id >= 0);
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = id;
  return cam;
}

std::string CameraNames(const mjModel* m) {
  std::string names;
  for (int i = 0; i < m->ncam; ++i) {
    const char* name = mj_id2name(m, mjOBJ_CAMERA, i);
    if (!names.empty()) names += ", ";
    names += name && name[0] ? name : "(unnamed #" + std::to_string(i) + ")";
  }
  return names;
}

}  // namespace armbench::video
