#include "video/camera.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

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
      case mjGEOM_CAPSULE:
      case mjGEOM_CYLINDER:  // along the local z axis, half-length size[1], radius size[0]
        for (int s = -1; s <= 1; s += 2) {
          double end[3];
          for (int i = 0; i < 3; ++i) end[i] = pos[i] + s * size[1] * mat[3 * i + 2];
          add(end, size[0]);
        }
        break;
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

namespace {

// The closest camera from one direction that sees every ball, in its own frame.
struct Fit {
  double right[3], up[3], forward[3];  // the camera's axes (world)
  double px, py, pz;                   // its position along them
  double tan_x, tan_y;                 // half-width and half-height of the filled view
  double mean_z;                       // the balls' mean depth coordinate
};

double Dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Fit FitBalls(const std::vector<Sphere>& balls, double fovy_deg, double aspect, double azimuth,
             double elevation) {
  // Camera frame as MuJoCo builds it for a free camera (mjv_updateCamera): forward from the
  // azimuth/elevation, up tilted with it, right = forward x up.
  const double kDeg = M_PI / 180;
  const double ca = std::cos(azimuth * kDeg), sa = std::sin(azimuth * kDeg);
  const double ce = std::cos(elevation * kDeg), se = std::sin(elevation * kDeg);
  Fit f = {{sa, -ca, 0}, {-se * ca, -se * sa, ce}, {ce * ca, ce * sa, se}, 0, 0, 0, 0, 0, 0};
  f.tan_y = kFramingFill * std::tan(0.5 * fovy_deg * kDeg);
  f.tan_x = f.tan_y * aspect;
  // Per axis (t = tan): x - px + r' <= t (z - pz) and px - x + r' <= t (z - pz) for every ball.
  // With lo = max(x + r' - t z), hi = min(x - r' + t z) they read lo + t pz <= px <= hi - t pz:
  // feasible iff pz <= (hi - lo) / (2 t), and px = (lo + hi) / 2 centres the projection.
  double lo_x = -1e300, hi_x = 1e300, lo_y = -1e300, hi_y = 1e300;
  const double grow_x = std::sqrt(1 + f.tan_x * f.tan_x), grow_y = std::sqrt(1 + f.tan_y * f.tan_y);
  for (const Sphere& b : balls) {
    const double x = Dot(b.centre, f.right), y = Dot(b.centre, f.up), z = Dot(b.centre, f.forward);
    lo_x = std::max(lo_x, x + b.radius * grow_x - f.tan_x * z);
    hi_x = std::min(hi_x, x - b.radius * grow_x + f.tan_x * z);
    lo_y = std::max(lo_y, y + b.radius * grow_y - f.tan_y * z);
    hi_y = std::min(hi_y, y - b.radius * grow_y + f.tan_y * z);
    f.mean_z += z / balls.size();
  }
  f.pz = std::min((hi_x - lo_x) / (2 * f.tan_x), (hi_y - lo_y) / (2 * f.tan_y));
  f.px = 0.5 * (lo_x + hi_x);
  f.py = 0.5 * (lo_y + hi_y);
  return f;
}

mjvCamera CameraOf(const Fit& f, double azimuth, double elevation) {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  cam.azimuth = azimuth;
  cam.elevation = elevation;
  // MuJoCo places the free camera at lookat - distance * forward: look at the balls' mean depth.
  cam.distance = std::max(f.mean_z - f.pz, 1e-3);
  for (int i = 0; i < 3; ++i)
    cam.lookat[i] = f.px * f.right[i] + f.py * f.up[i] + (f.pz + cam.distance) * f.forward[i];
  return cam;
}

// Fraction of the view's height the balls span, seen from the fitted camera.
double HeightFraction(const Fit& f, const std::vector<Sphere>& balls) {
  double lo = 1e300, hi = -1e300;
  for (const Sphere& b : balls) {
    const double depth = Dot(b.centre, f.forward) - f.pz;
    if (!(depth > 0)) continue;
    const double v = (Dot(b.centre, f.up) - f.py) / depth, r = b.radius / depth;
    lo = std::min(lo, v - r);
    hi = std::max(hi, v + r);
  }
  return hi < lo ? 0 : (hi - lo) / (2 * f.tan_y / kFramingFill);
}

}  // namespace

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
  return CameraOf(FitBalls(balls, fovy_deg, aspect, azimuth, elevation), azimuth, elevation);
}

mjvCamera MotionCamera(const std::vector<std::vector<Sphere>>& poses, double fovy_deg,
                       double aspect, double* median_fraction) {
  std::vector<Sphere> all;
  for (const auto& p : poses) all.insert(all.end(), p.begin(), p.end());
  double best = -1, best_elevation = kFreeCameraElevation;
  for (double elevation : kMotionCameraElevations) {
    const Fit f = FitBalls(all, fovy_deg, aspect, kFreeCameraAzimuth, elevation);
    std::vector<double> fractions;
    for (const auto& p : poses) fractions.push_back(HeightFraction(f, p));
    if (fractions.empty()) break;
    std::nth_element(fractions.begin(), fractions.begin() + fractions.size() / 2, fractions.end());
    const double median = fractions[fractions.size() / 2];
    if (median > best + 1e-9) {
      best = median;
      best_elevation = elevation;
    }
  }
  if (median_fraction) *median_fraction = std::max(best, 0.0);
  return FramingCamera(all, fovy_deg, aspect, kFreeCameraAzimuth, best_elevation);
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
