// SPDX-License-Identifier: MIT
#include "model/dh.h"

#include "core/error.h"

namespace armbench {
namespace {

Eigen::Isometry3d RotX(double angle) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()));
}
Eigen::Isometry3d RotZ(double angle) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
}
Eigen::Isometry3d TransX(double s) { return Eigen::Isometry3d(Eigen::Translation3d(s, 0, 0)); }
Eigen::Isometry3d TransZ(double s) { return Eigen::Isometry3d(Eigen::Translation3d(0, 0, s)); }

}  // namespace

Eigen::Isometry3d StandardDhLink(const DhRow& row, double q) {
  return RotZ(q + row.theta_offset) * TransZ(row.d) * TransX(row.a) * RotX(row.alpha);
}

Eigen::Isometry3d ModifiedDhLink(const DhRow& row, double q) {
  return RotX(row.alpha) * TransX(row.a) * RotZ(q + row.theta_offset) * TransZ(row.d);
}

std::vector<Eigen::Isometry3d> StandardDhFrames(const DhTable& rows, const Eigen::VectorXd& q) {
  return DhFrames(DhConvention::kStandard, rows, q);
}

std::vector<Eigen::Isometry3d> ModifiedDhFrames(const DhTable& rows, const Eigen::VectorXd& q) {
  return DhFrames(DhConvention::kModified, rows, q);
}

std::vector<Eigen::Isometry3d> DhFrames(DhConvention convention, const DhTable& rows,
                                        const Eigen::VectorXd& q) {
  ARMBENCH_DEMAND(static_cast<std::size_t>(q.size()) == rows.size());
  std::vector<Eigen::Isometry3d> frames;
  frames.reserve(rows.size() + 1);
  frames.push_back(Eigen::Isometry3d::Identity());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Eigen::Isometry3d link = convention == DhConvention::kStandard
                                       ? StandardDhLink(rows[i], q[i])
                                       : ModifiedDhLink(rows[i], q[i]);
    frames.push_back(frames.back() * link);
  }
  return frames;
}

std::vector<JointAxis> DhJointAxes(DhConvention convention, const DhTable& rows,
                                   const Eigen::VectorXd& q) {
  const std::vector<Eigen::Isometry3d> frames = DhFrames(convention, rows, q);
  std::vector<JointAxis> axes;
  axes.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    // Standard: joint i+1 (0-based i) turns about z of frame {i}; modified: about z of {i+1}.
    const Eigen::Isometry3d& f = convention == DhConvention::kStandard ? frames[i] : frames[i + 1];
    axes.push_back({f.translation(), f.linear().col(2)});
  }
  return axes;
}

}  // namespace armbench
