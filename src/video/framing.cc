// SPDX-License-Identifier: MIT
#include "video/framing.h"

#include <algorithm>
#include <cmath>

namespace armbench::video {
namespace {

double Dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

View ViewOf(double fovy_deg, double aspect, double azimuth, double elevation) {
  // Camera frame as MuJoCo builds it for a free camera (mjv_updateCamera): forward from the
  // azimuth/elevation, up tilted with it, right = forward x up.
  const double kDeg = M_PI / 180;
  const double ca = std::cos(azimuth * kDeg), sa = std::sin(azimuth * kDeg);
  const double ce = std::cos(elevation * kDeg), se = std::sin(elevation * kDeg);
  View v = {{sa, -ca, 0}, {-se * ca, -se * sa, ce}, {ce * ca, ce * sa, se}, 0, 0, 0, 0};
  v.tan_y = kFramingFill * std::tan(0.5 * fovy_deg * kDeg);
  v.tan_x = v.tan_y * aspect;
  v.grow_x = std::sqrt(1 + v.tan_x * v.tan_x);
  v.grow_y = std::sqrt(1 + v.tan_y * v.tan_y);
  return v;
}

void Extent::Merge(const Extent& e) {
  lo_x = std::max(lo_x, e.lo_x);
  hi_x = std::min(hi_x, e.hi_x);
  lo_y = std::max(lo_y, e.lo_y);
  hi_y = std::min(hi_y, e.hi_y);
  sum_z += e.sum_z;
  n += e.n;
}

Extent ExtentOf(const View& v, const std::vector<Sphere>& balls) {
  Extent e;
  for (const Sphere& b : balls) {
    const double x = Dot(b.centre, v.right), y = Dot(b.centre, v.up), z = Dot(b.centre, v.forward);
    e.lo_x = std::max(e.lo_x, x + b.radius * v.grow_x - v.tan_x * z);
    e.hi_x = std::min(e.hi_x, x - b.radius * v.grow_x + v.tan_x * z);
    e.lo_y = std::max(e.lo_y, y + b.radius * v.grow_y - v.tan_y * z);
    e.hi_y = std::min(e.hi_y, y - b.radius * v.grow_y + v.tan_y * z);
    e.sum_z += z;
    ++e.n;
  }
  return e;
}

ViewPoint TightestOf(const View& v, const Extent& e) {
  ViewPoint p;
  p.pz = std::min((e.hi_x - e.lo_x) / (2 * v.tan_x), (e.hi_y - e.lo_y) / (2 * v.tan_y));
  p.px = 0.5 * (e.lo_x + e.hi_x);
  p.py = 0.5 * (e.lo_y + e.hi_y);
  return p;
}

double DeepestSeeing(const View& v, const Extent& e, double px, double py) {
  return std::min(std::min(px - e.lo_x, e.hi_x - px) / v.tan_x,
                  std::min(py - e.lo_y, e.hi_y - py) / v.tan_y);
}

mjvCamera CameraAt(const View& v, const ViewPoint& p, double lookat_z, double azimuth,
                   double elevation) {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  cam.azimuth = azimuth;
  cam.elevation = elevation;
  cam.distance = std::max(lookat_z - p.pz, 1e-3);
  for (int i = 0; i < 3; ++i)
    cam.lookat[i] = p.px * v.right[i] + p.py * v.up[i] + (p.pz + cam.distance) * v.forward[i];
  return cam;
}

double HeightFraction(const View& v, const ViewPoint& p, const std::vector<Sphere>& balls) {
  double lo = 1e300, hi = -1e300;
  for (const Sphere& b : balls) {
    const double depth = Dot(b.centre, v.forward) - p.pz;
    if (!(depth > 0)) continue;
    const double y = (Dot(b.centre, v.up) - p.py) / depth, r = b.radius / depth;
    lo = std::min(lo, y - r);
    hi = std::max(hi, y + r);
  }
  return hi < lo ? 0 : (hi - lo) / (2 * v.tan_y / kFramingFill);
}

}  // namespace armbench::video
