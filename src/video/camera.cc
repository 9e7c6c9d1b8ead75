// SPDX-License-Identifier: MIT
#include "video/camera.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "video/framing.h"

namespace armbench::video {

void AddArmSpheres(const mjModel* m, const mjData* d, std::vector<Sphere>* out) {
  auto add = [out](const double* c, double r) { out->push_back(Sphere{{c[0], c[1], c[2]}, r}); };
  for (int g = 0; g < m->ngeom; ++g) {
    const int type = m->geom_type[g];
    const double* pos = d->geom_xpos + 3 * g;
    const double* mat = d->geom_xmat + 9 * g;  // row-major: column k is the geom's local axis k
    const double* size = m->geom_size + 3 * g;
    switch (type) {
      case mjGEOM_PLANE:
      case mjGEOM_HFIELD:
        break;
      case mjGEOM_CAPSULE:  // along the local z axis, half-length size[1], radius size[0]
        for (int s = -1; s <= 1; s += 2) {
          double end[3];
          for (int i = 0; i < 3; ++i) end[i] = pos[i] + s * size[1] * mat[3 * i + 2];
          add(end, size[0]);
        }
        break;
      case mjGEOM_CYLINDER: {
        // Each end disc by the corners of the octagon around it (radius r / cos(pi / 8)): a
        // ball of radius r at each end would reach r beyond the flat end (the ARM3's flat
        // base would frame 8 cm under the floor).
        const double rim = size[0] / std::cos(M_PI / 8);
        for (int s = -1; s <= 1; s += 2)
          for (int k = 0; k < 8; ++k) {
            const double c = rim * std::cos(k * M_PI / 4), sn = rim * std::sin(k * M_PI / 4);
            double p[3];
            for (int i = 0; i < 3; ++i)
              p[i] = pos[i] + s * size[1] * mat[3 * i + 2] + c * mat[3 * i] + sn * mat[3 * i + 1];
            add(p, 0);
          }
        break;
      }
      case mjGEOM_BOX:
        for (int corner = 0; corner < 8; ++corner) {
          double p[3];
          for (int i = 0; i < 3; ++i) {
            p[i] = pos[i];
            for (int k = 0; k < 3; ++k)
              p[i] += ((corner >> k) & 1 ? 1 : -1) * size[k] * mat[3 * i + k];
          }
          add(p, 0);
        }
        break;
      case mjGEOM_SPHERE:
        add(pos, size[0]);
        break;
      default:
        add(pos, m->geom_rbound[g]);
    }
  }
}

mjvCamera FramingCamera(const std::vector<Sphere>& balls, double fovy_deg, double aspect,
                        double azimuth, double elevation) {
  if (balls.empty()) {
    mjvCamera cam;
    mjv_defaultCamera(&cam);
    cam.type = mjCAMERA_FREE;
    cam.azimuth = azimuth;
    cam.elevation = elevation;
    return cam;
  }
  const View v = ViewOf(fovy_deg, aspect, azimuth, elevation);
  const Extent e = ExtentOf(v, balls);
  // Looking at the balls' mean depth.
  return CameraAt(v, TightestOf(v, e), e.MeanDepth(), azimuth, elevation);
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
