// SPDX-License-Identifier: MIT
#include "scenario/reference_check.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "model/arm_model.h"

namespace armbench {
namespace {

std::string JointLabelOf(const std::vector<std::string>& names, int j) {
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
                JointLabelOf(names, j).c_str(), lo, hi, q);
  return buf;
}

// Sample k of `samples` over `ticks` control ticks, at tick k * ticks / samples: every tick when
// there are few, evenly spread otherwise (k = samples is the last tick).
double SampleTime(long k, long ticks, long samples, double control_period) {
  return static_cast<double>(k * (ticks / samples) + (k * (ticks % samples)) / samples) *
         control_period;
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
    const double t = SampleTime(k, ticks, samples, control_period);
    reference.Evaluate(t, q, qd, qdd);
    for (int j = 0; j < n; ++j) {
      char when[64];
      std::snprintf(when, sizeof(when), " at t = %.6g s", t);
      if (!std::isfinite(q[j]) || !std::isfinite(qd[j]) || !std::isfinite(qdd[j]))
        throw InputError(
            file, "reference",
            "expected a finite angle, velocity and acceleration for " +
                JointLabelOf(joint_names, j) + when + ", got " +
                (std::isfinite(q[j]) ? (std::isfinite(qd[j]) ? "acceleration " : "velocity ")
                                     : "angle ") +
                "Inf or NaN");
      const std::string complaint = RangeComplaint(m, joint_names, j, q[j]);
      if (!complaint.empty()) throw InputError(file, "reference", complaint + when);
    }
  }
}

void CheckReferenceTorque(const Reference& reference, const mjModel* m, const ArmLayout& layout,
                          const FrictionParams& friction, double duration, double control_period,
                          const std::string& file) {
  const int n = layout.n;
  const long ticks = std::max(1L, std::lround(duration / control_period));
  const long samples = std::min(ticks, kTorqueSamples);
  MjDataPtr d(mj_makeData(m));
  Eigen::VectorXd q(n), qd(n), qdd(n), f(n);
  Eigen::VectorXd acc = Eigen::VectorXd::Zero(m->nv), macc(m->nv);
  for (long k = 0; k <= samples; ++k) {
    const double t = SampleTime(k, ticks, samples, control_period);
    reference.Evaluate(t, q, qd, qdd);
    for (int j = 0; j < n; ++j) {
      d->qpos[m->jnt_qposadr[j]] = q[j];
      d->qvel[m->jnt_dofadr[j]] = qd[j];
    }
    mj_fwdPosition(m, d.get());  // M(q) and the kinematics
    mj_fwdVelocity(m, d.get());  // qfrc_bias = c(q, qd) + g(q), qfrc_passive
    for (int j = 0; j < n; ++j) acc[m->jnt_dofadr[j]] = qdd[j];
    mj_mulM(m, d.get(), macc.data(), acc.data());
    FrictionTorque(friction, qd, f);
    for (int j = 0; j < n; ++j) {
      const int v = m->jnt_dofadr[j];
      const double tau = macc[v] + d->qfrc_bias[v] - d->qfrc_passive[v] + f[j];
      if (!(std::fabs(tau) > layout.tau_max[j])) continue;
      char buf[400];
      std::snprintf(buf, sizeof(buf),
                    "expected a trajectory the motors can follow: inverse dynamics along it needs "
                    "%.4g N m at %s at t = %.6g s, beyond its torque limit %.4g N m; lower the "
                    "amplitudes or their frequencies (reference kind excitation: range_fraction, "
                    "speed_limit), or move the setpoint",
                    tau, JointLabelOf(layout.joint_names, j).c_str(), t, layout.tau_max[j]);
      throw InputError(file, "reference", buf);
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
