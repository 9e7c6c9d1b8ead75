#include "scenario/reference_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace armbench {
namespace {

std::string JointLabel(const std::vector<std::string>& names, int j) {
  const std::string name = j < static_cast<int>(names.size()) ? names[j] : "";
  return "joint '" + name + "' (" + std::to_string(j + 1) + ")";
}

// Empty when q_j is inside joint j's range (or the joint is not limited), else the complaint.
std::string RangeComplaint(const mjModel* m, const std::vector<std::string>& names, int j,
                           double q) {
  if (!m->jnt_limited[j]) return "";
  const double lo = m->jnt_range[2 * j], hi = m->jnt_range[2 * j + 1];
  if (q >= lo && q <= hi) return "";
  char buf[200];
  std::snprintf(buf, sizeof(buf), "expected an angle inside %s's range [%.6g, %.6g] rad, got %.6g",
                JointLabel(names, j).c_str(), lo, hi, q);
  return buf;
}

}  // namespace

void CheckReferenceOnPlant(const Reference& reference, const mjModel* m,
                           const std::vector<std::string>& joint_names, double duration,
                           double control_period, const std::string& file) {
  const int n = m->njnt;
  const long ticks = std::max(1L, std::lround(duration / control_period));
  const long samples = std::min(ticks, kReferenceSamples);
  Eigen::VectorXd q(n), qd(n), qdd(n);
  for (long k = 0; k <= samples; ++k) {
    // Tick index k * ticks / samples: every tick when there are few, evenly spread otherwise.
    const double t =
        static_cast<double>(k * (ticks / samples) + (k * (ticks % samples)) / samples) *
        control_period;
    reference.Evaluate(t, q, qd, qdd);
    for (int j = 0; j < n; ++j) {
      char when[64];
      std::snprintf(when, sizeof(when), " at t = %.6g s", t);
      if (!std::isfinite(q[j]) || !std::isfinite(qd[j]) || !std::isfinite(qdd[j]))
        throw InputError(
            file, "reference",
            "expected a finite angle, velocity and acceleration for " + JointLabel(joint_names, j) +
                when + ", got " +
                (std::isfinite(q[j]) ? (std::isfinite(qd[j]) ? "acceleration " : "velocity ")
                                     : "angle ") +
                "Inf or NaN");
      const std::string complaint = RangeComplaint(m, joint_names, j, q[j]);
      if (!complaint.empty()) throw InputError(file, "reference", complaint + when);
    }
  }
}

void CheckInsideJointRanges(const Eigen::VectorXd& q, const mjModel* m,
                            const std::vector<std::string>& joint_names, const std::string& file,
                            const std::string& path) {
  for (int j = 0; j < std::min<int>(m->njnt, q.size()); ++j) {
    const std::string complaint = RangeComplaint(m, joint_names, j, q[j]);
    if (!complaint.empty()) throw InputError(file, path + "[" + std::to_string(j) + "]", complaint);
  }
}

}  // namespace armbench
