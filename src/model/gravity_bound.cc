// SPDX-License-Identifier: MIT
#include "model/gravity_bound.h"

#include <cmath>
#include <vector>

#include "core/error.h"
#include "math/constants.h"

namespace armbench {
namespace {

constexpr double kFinalStep = 1e-9;  // [rad], refinement stops below this step
constexpr int kMaxSweeps = 100000;   // guards against chasing round-off on a flat |G_i|

// Compass search for a local max of |G_i| from q (in/out); returns the max found.
double RefineMax(NominalDynamics& dyn, int i, double step, Eigen::VectorXd& q, Eigen::VectorXd& g) {
  dyn.Gravity(q, g);
  double best = std::fabs(g[i]);
  Eigen::VectorXd trial = q;
  for (int sweep = 0; sweep < kMaxSweeps && step > kFinalStep; ++sweep) {
    bool improved = false;
    for (int j = 0; j < q.size(); ++j) {
      for (double sign : {1.0, -1.0}) {
        trial = q;
        trial[j] += sign * step;
        dyn.Gravity(trial, g);
        if (std::fabs(g[i]) > best) {
          best = std::fabs(g[i]);
          q = trial;
          improved = true;
        }
      }
    }
    if (!improved) step *= 0.5;
  }
  return best;
}

}  // namespace

Eigen::VectorXd GravityBounds(NominalDynamics& dyn, int samples_per_joint) {
  const int n = dyn.n();
  ARMBENCH_DEMAND(n >= 1 && samples_per_joint >= 2);
  ARMBENCH_DEMAND(std::pow(static_cast<double>(samples_per_joint), n) <= 1e9);
  const double spacing = 2 * kPi / samples_per_joint;

  // Grid pass: keep, per joint, the grid point with the largest |G_i|.
  Eigen::VectorXd best = Eigen::VectorXd::Constant(n, -1.0);
  std::vector<Eigen::VectorXd> argmax(n, Eigen::VectorXd::Zero(n));
  std::vector<int> index(n, 0);  // odometer over the grid
  Eigen::VectorXd q(n), g(n);
  for (;;) {
    for (int j = 0; j < n; ++j) q[j] = -kPi + spacing * index[j];
    dyn.Gravity(q, g);
    for (int i = 0; i < n; ++i) {
      if (std::fabs(g[i]) > best[i]) {
        best[i] = std::fabs(g[i]);
        argmax[i] = q;
      }
    }
    int j = 0;
    while (j < n && ++index[j] == samples_per_joint) index[j++] = 0;
    if (j == n) break;
  }

  // Refinement: a joint whose gravity torque vanishes everywhere on the grid (e.g. joint 1 of
  // an arm with a vertical first axis) is refined too; it stays at 0 (up to round-off).
  for (int i = 0; i < n; ++i) best[i] = RefineMax(dyn, i, spacing / 2, argmax[i], g);
  return best;
}

}  // namespace armbench
