// SPDX-License-Identifier: MIT
#include "video/follow_camera.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "video/framing.h"

namespace armbench::video {
namespace {

// Signals over the frames; a frame before the first or after the last holds the end's value.
using Signal = std::vector<double>;

double At(const Signal& x, long j) {
  return x[static_cast<size_t>(std::clamp(j, 0L, static_cast<long>(x.size()) - 1))];
}

// Hann-weighted mean over frames i - k .. i + k (weights 1/2 (1 + cos(pi j / (k + 1))), all
// positive, the same for every frame: a signal's per-frame change bound is kept).
Signal HannMean(const Signal& x, int k) {
  Signal w(2 * k + 1);
  double sum = 0;
  for (int j = -k; j <= k; ++j) sum += w[j + k] = 0.5 * (1 + std::cos(M_PI * j / (k + 1)));
  Signal y(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    double s = 0;
    for (int j = -k; j <= k; ++j) s += w[j + k] * At(x, static_cast<long>(i) + j);
    y[i] = s / sum;
  }
  return y;
}

// Maximum over frames i - k .. i + k: at frame i it is at least every value whose window holds
// i, so a mean over frame i's window of these maxima stays above x[i].
Signal WindowMax(const Signal& x, int k) {
  Signal y(x.size());
  for (size_t i = 0; i < x.size(); ++i) {
    y[i] = x[i];
    for (int j = -k; j <= k; ++j) y[i] = std::max(y[i], At(x, static_cast<long>(i) + j));
  }
  return y;
}

// The smallest signal above x that changes by at most `step` per frame.
Signal LipschitzAbove(Signal x, double step) {
  for (size_t i = 1; i < x.size(); ++i) x[i] = std::max(x[i], x[i - 1] - step);
  for (size_t i = x.size(); i-- > 1;) x[i - 1] = std::max(x[i - 1], x[i] - step);
  return x;
}

// A smooth signal above `least` that changes by at most `step` per frame: the Lipschitz
// envelope, its maximum over the window, then the window's Hann mean (each keeps the step
// bound; the maximum keeps the mean above `least`).
Signal SmoothAbove(const Signal& least, double step, int k) {
  return HannMean(WindowMax(LipschitzAbove(least, step), k), k);
}

// Moves (x, y) towards the targets by at most step[i] from frame i - 1 to i, once forwards and
// once backwards, and keeps the mean of the two: each changes by at most step[i], so does the
// mean, and the forward pass's lag and the backward pass's lead cancel where the target moves
// evenly.
void SlewLimit(Signal* x, Signal* y, const Signal& steps) {
  const size_t n = x->size();
  Signal fx(n), fy(n), bx(n), by(n);
  const auto follow = [](double tx, double ty, double px, double py, double step, double* ox,
                         double* oy) {
    const double dx = tx - px, dy = ty - py, d = std::hypot(dx, dy);
    const double s = d > step ? step / d : 1;
    *ox = px + s * dx;
    *oy = py + s * dy;
  };
  fx[0] = (*x)[0];
  fy[0] = (*y)[0];
  for (size_t i = 1; i < n; ++i)
    follow((*x)[i], (*y)[i], fx[i - 1], fy[i - 1], steps[i], &fx[i], &fy[i]);
  bx[n - 1] = (*x)[n - 1];
  by[n - 1] = (*y)[n - 1];
  for (size_t i = n - 1; i-- > 0;)
    follow((*x)[i], (*y)[i], bx[i + 1], by[i + 1], steps[i + 1], &bx[i], &by[i]);
  for (size_t i = 0; i < n; ++i) {
    (*x)[i] = 0.5 * (fx[i] + bx[i]);
    (*y)[i] = 0.5 * (fy[i] + by[i]);
  }
}

// The following path from one view direction.
FollowPath PathFrom(const View& v, double azimuth, double elevation, const FollowPace& pace,
                    const std::vector<std::vector<Sphere>>& frames,
                    const std::vector<double>& times, const std::vector<Sphere>& ghost) {
  const size_t n = frames.size();
  const double dt = n > 1 ? (times.back() - times.front()) / static_cast<double>(n - 1) : 0;
  const int k = dt > 0 ? static_cast<int>(std::lround(pace.smoothing / dt)) : 0;
  const Extent ghost_extent = ExtentOf(v, ghost);
  // What each frame must keep in view (its arm, and its ghost when near), where the closest
  // camera of that is, and how far the closest camera of the arm alone is from it.
  std::vector<Extent> kept(n);
  Signal cx(n), cy(n), depth(n);
  for (size_t i = 0; i < n; ++i) {
    kept[i] = ExtentOf(v, frames[i]);
    const double arm_z = kept[i].MeanDepth(), arm_distance = arm_z - TightestOf(v, kept[i]).pz;
    if (!ghost.empty()) {
      Extent both = kept[i];
      both.Merge(ghost_extent);
      if (arm_z - TightestOf(v, both).pz <= kGhostNearFactor * arm_distance) kept[i] = both;
    }
    const ViewPoint target = TightestOf(v, kept[i]);
    cx[i] = target.px;
    cy[i] = target.py;
    depth[i] = kept[i].MeanDepth();
  }
  FollowPath path;
  path.pace = pace;
  path.max_zoom_step = pace.zoom * dt;
  path.max_lateral_step = pace.lateral * dt;
  // The lookat point sits at the arm's depth, smoothed over the gentlest pace's window at
  // least (the camera's position is lookat_z - distance: both smooth), so the camera's distance
  // is its distance to the arm.
  const int depth_k =
      std::max(k, dt > 0 ? static_cast<int>(std::lround(kFollowPaces[0].smoothing / dt)) : 0);
  const Signal lookat_z = HannMean(depth, depth_k);
  // The distance must stay above lookat_z - (the closest camera that sees the frame); in
  // logarithms, so the limit is on the ratio of consecutive distances (the zoom).
  Signal least(n);
  for (size_t i = 0; i < n; ++i)
    least[i] = std::log(std::max(lookat_z[i] - TightestOf(v, kept[i]).pz, 1e-6));
  // Whatever the lateral path, the distance cannot come out under this one (the closest camera
  // of a frame is the closest over every lateral position, and SmoothAbove is monotone): the
  // lateral speed limit, in distances per second, holds against it.
  const Signal at_least = SmoothAbove(least, path.max_zoom_step, k);
  Signal steps(n, 0);
  for (size_t i = 1; i < n; ++i)
    steps[i] = path.max_lateral_step * std::exp(std::min(at_least[i], at_least[i - 1]));
  Signal px = HannMean(cx, k), py = HannMean(cy, k);
  SlewLimit(&px, &py, steps);
  Signal need(n);
  for (size_t i = 0; i < n; ++i)
    need[i] = std::log(std::max(lookat_z[i] - DeepestSeeing(v, kept[i], px[i], py[i]), 1e-6));
  const Signal log_d = SmoothAbove(need, path.max_zoom_step, k);
  Signal pz(n);
  for (size_t i = 0; i < n; ++i) pz[i] = lookat_z[i] - std::exp(log_d[i]);

  path.low_fraction = 1e300;
  for (size_t i = 0; i < n; ++i) {
    const ViewPoint p{px[i], py[i], pz[i]};
    path.cameras.push_back(CameraAt(v, p, lookat_z[i], azimuth, elevation));
    path.low_fraction = std::min(path.low_fraction, HeightFraction(v, p, frames[i]));
  }
  return path;
}

}  // namespace

FollowPath FollowCameras(const std::vector<std::vector<Sphere>>& frames,
                         const std::vector<double>& times, const std::vector<Sphere>& ghost,
                         double fovy_deg, double aspect, double min_fraction) {
  ARMBENCH_DEMAND(frames.size() == times.size() && !frames.empty());
  // The gentlest pace that keeps the arm at min_fraction, from the first elevation that does;
  // else the largest low_fraction.
  FollowPath best;
  for (const FollowPace& pace : kFollowPaces)
    for (const double elevation : kFollowElevations) {
      const View v = ViewOf(fovy_deg, aspect, kFreeCameraAzimuth, elevation);
      FollowPath path = PathFrom(v, kFreeCameraAzimuth, elevation, pace, frames, times, ghost);
      if (path.low_fraction >= min_fraction) return path;
      if (best.cameras.empty() || path.low_fraction > best.low_fraction + 1e-9)
        best = std::move(path);
    }
  return best;
}

}  // namespace armbench::video
