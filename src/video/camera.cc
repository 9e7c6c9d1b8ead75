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

double Dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// The camera's axes for one view direction, and the half-width and half-height of the filled
// view (tan of the half angles times kFramingFill).
struct View {
  double right[3], up[3], forward[3];
  double tan_x, tan_y;
  double grow_x, grow_y;  // sqrt(1 + tan^2): a ball's radius as seen against the frustum plane
};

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

// What a camera position must satisfy to see a set of balls, per axis (t = tan):
// x - px + r' <= t (z - pz) and px - x + r' <= t (z - pz) for every ball. With
// lo = max(x + r' - t z), hi = min(x - r' + t z) they read lo + t pz <= px <= hi - t pz. The
// extent of a union of sets is the max of the lo's and the min of the hi's.
struct Extent {
  double lo_x = -1e300, hi_x = 1e300, lo_y = -1e300, hi_y = 1e300;
  double sum_z = 0;  // for the balls' mean depth coordinate
  long n = 0;
  void Merge(const Extent& e) {
    lo_x = std::max(lo_x, e.lo_x);
    hi_x = std::min(hi_x, e.hi_x);
    lo_y = std::max(lo_y, e.lo_y);
    hi_y = std::min(hi_y, e.hi_y);
    sum_z += e.sum_z;
    n += e.n;
  }
};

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

// A camera position in the view's frame (right, up, forward) and the depth it looks at.
struct Fit {
  double px = 0, py = 0, pz = 0;
  double mean_z = 0;  // the balls' mean depth coordinate
};

// The closest camera that sees every ball of the extent: feasible iff pz <= (hi - lo) / (2 t)
// on both axes, and px = (lo + hi) / 2 centres the projection.
Fit FitOf(const View& v, const Extent& e) {
  Fit f;
  f.pz = std::min((e.hi_x - e.lo_x) / (2 * v.tan_x), (e.hi_y - e.lo_y) / (2 * v.tan_y));
  f.px = 0.5 * (e.lo_x + e.hi_x);
  f.py = 0.5 * (e.lo_y + e.hi_y);
  f.mean_z = e.n ? e.sum_z / e.n : 0;
  return f;
}

mjvCamera CameraOf(const View& v, const Fit& f, double azimuth, double elevation) {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  cam.type = mjCAMERA_FREE;
  cam.azimuth = azimuth;
  cam.elevation = elevation;
  // MuJoCo places the free camera at lookat - distance * forward: look at the balls' mean depth.
  cam.distance = std::max(f.mean_z - f.pz, 1e-3);
  for (int i = 0; i < 3; ++i)
    cam.lookat[i] = f.px * v.right[i] + f.py * v.up[i] + (f.pz + cam.distance) * v.forward[i];
  return cam;
}

// Fraction of the view's height the balls span, seen from the camera at f.
double HeightFraction(const View& v, const Fit& f, const std::vector<Sphere>& balls) {
  double lo = 1e300, hi = -1e300;
  for (const Sphere& b : balls) {
    const double depth = Dot(b.centre, v.forward) - f.pz;
    if (!(depth > 0)) continue;
    const double y = (Dot(b.centre, v.up) - f.py) / depth, r = b.radius / depth;
    lo = std::min(lo, y - r);
    hi = std::max(hi, y + r);
  }
  return hi < lo ? 0 : (hi - lo) / (2 * v.tan_y / kFramingFill);
}

// Weight of a frame dt [s] from the centre of a smoothing window of half-width w: a Hann
// window, so a frame entering or leaving the window moves the camera by nothing at first.
double HannWeight(double dt, double w) { return 0.5 * (1 + std::cos(M_PI * dt / w)); }

// The following cameras from one view direction (FollowCameras), and their height fractions.
std::vector<Fit> FollowFits(const View& v, const std::vector<std::vector<Sphere>>& frames,
                            const std::vector<double>& times, const std::vector<Sphere>& ghost,
                            double window, std::vector<double>* fractions) {
  const size_t n = frames.size();
  const Extent ghost_extent = ExtentOf(v, ghost);
  std::vector<Extent> own(n);
  for (size_t i = 0; i < n; ++i) {
    own[i] = ExtentOf(v, frames[i]);
    own[i].Merge(ghost_extent);
  }
  // Frames [begin[i], end[i]) lie within the window around frame i (times are in order).
  std::vector<size_t> begin(n), end(n);
  for (size_t i = 0, b = 0, e = 0; i < n; ++i) {
    while (times[b] < times[i] - window) ++b;
    while (e < n && times[e] <= times[i] + window) ++e;
    begin[i] = b;
    end[i] = e;
  }
  // Fit i sees every frame of its window, so every fit of frame i's window sees frame i.
  std::vector<Fit> windowed(n);
  for (size_t i = 0; i < n; ++i) {
    Extent u;
    for (size_t j = begin[i]; j < end[i]; ++j) u.Merge(own[j]);
    windowed[i] = FitOf(v, u);
  }
  // A camera sees a ball where its position satisfies linear inequalities: the set of
  // positions that see frame i is convex, and so holds any weighted mean of those fits.
  std::vector<Fit> smooth(n);
  fractions->resize(n);
  for (size_t i = 0; i < n; ++i) {
    double sum = 0;
    Fit& s = smooth[i];
    for (size_t j = begin[i]; j < end[i]; ++j) {
      const double w = HannWeight(times[j] - times[i], window) + 1e-12;
      s.px += w * windowed[j].px;
      s.py += w * windowed[j].py;
      s.pz += w * windowed[j].pz;
      s.mean_z += w * windowed[j].mean_z;
      sum += w;
    }
    s.px /= sum;
    s.py /= sum;
    s.pz /= sum;
    s.mean_z /= sum;
    (*fractions)[i] = HeightFraction(v, s, frames[i]);
  }
  return smooth;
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
  const View v = ViewOf(fovy_deg, aspect, azimuth, elevation);
  return CameraOf(v, FitOf(v, ExtentOf(v, balls)), azimuth, elevation);
}

std::vector<mjvCamera> FollowCameras(const std::vector<std::vector<Sphere>>& frames,
                                     const std::vector<double>& times,
                                     const std::vector<Sphere>& ghost, double fovy_deg,
                                     double aspect, double window, double* low_fraction) {
  ARMBENCH_DEMAND(frames.size() == times.size() && !frames.empty());
  double best = -1, best_elevation = kFreeCameraElevation;
  std::vector<double> fractions;
  for (double elevation : kMotionCameraElevations) {
    const View v = ViewOf(fovy_deg, aspect, kFreeCameraAzimuth, elevation);
    FollowFits(v, frames, times, ghost, window, &fractions);
    const size_t k = fractions.size() / 10;  // the 10th percentile: the small arm's frames
    std::nth_element(fractions.begin(), fractions.begin() + k, fractions.end());
    if (fractions[k] > best + 1e-9) {
      best = fractions[k];
      best_elevation = elevation;
    }
  }
  if (low_fraction) *low_fraction = std::max(best, 0.0);
  const View v = ViewOf(fovy_deg, aspect, kFreeCameraAzimuth, best_elevation);
  std::vector<mjvCamera> cameras;
  for (const Fit& f : FollowFits(v, frames, times, ghost, window, &fractions))
    cameras.push_back(CameraOf(v, f, kFreeCameraAzimuth, best_elevation));
  return cameras;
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
