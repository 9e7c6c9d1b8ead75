// SPDX-License-Identifier: MIT
// Denavit-Hartenberg forward kinematics in both conventions, used to build and check the MJCF
// arm models (models/er3.xml) against the parameter table they come from.
//
// A DhRow holds one table row. Which link the row's (a, alpha) belong to depends on the
// convention, and the two readings of the same numbers give different arms:
//   standard (distal) DH:   T_{i-1,i} = RotZ(q_i + theta_offset_i) TransZ(d_i) TransX(a_i)
//   RotX(alpha_i) modified (Craig) DH:    T_{i-1,i} = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(q_i +
//   theta_offset_i)
//                                       TransZ(d_i)
// with, for modified DH, row i holding (a_{i-1}, alpha_{i-1}, d_i, theta_i) as Table 1 of the
// observer paper labels its columns.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <iterator>
#include <vector>

namespace armbench {

struct DhRow {
  double a = 0;             // [m]
  double alpha = 0;         // [rad]
  double d = 0;             // [m]
  double theta_offset = 0;  // [rad], added to the joint angle
};

using DhTable = std::vector<DhRow>;

enum class DhConvention { kStandard, kModified };

// Efort ER3, observer paper Table 1 (section 4.1), rows i = 1..6, numbers exactly as printed.
// Columns printed as a_{i-1}, alpha_{i-1}, d_i, theta_i. armbench reads them as standard DH (see
// models/er3.xml and tests/model/test_er3_model.cc for why).
inline constexpr double kHalfPi = 1.57079632679489661923;
inline constexpr DhRow kEr3DhRows[6] = {
    {0.0, kHalfPi, 0.3675, 0.0},  //
    {0.295, 0.0, 0.0, kHalfPi},   //
    {0.037, kHalfPi, 0.0, 0.0},   //
    {0.0, kHalfPi, 0.2955, 0.0},  //
    {0.0, -kHalfPi, 0.0, 0.0},    //
    {0.0, 0.0, 0.0785, 0.0},      //
};
inline DhTable Er3DhTable() { return DhTable(std::begin(kEr3DhRows), std::end(kEr3DhRows)); }

// One link transform T_{i-1,i}(q) of the given row (formulas above).
Eigen::Isometry3d StandardDhLink(const DhRow& row, double q);
Eigen::Isometry3d ModifiedDhLink(const DhRow& row, double q);

// Frames T_{0,i}(q), i = 0..n (n + 1 entries, the first is the identity base frame {0}).
// q.size() must equal rows.size(). The last frame is the flange frame {n}.
std::vector<Eigen::Isometry3d> StandardDhFrames(const DhTable& rows, const Eigen::VectorXd& q);
std::vector<Eigen::Isometry3d> ModifiedDhFrames(const DhTable& rows, const Eigen::VectorXd& q);
std::vector<Eigen::Isometry3d> DhFrames(DhConvention convention, const DhTable& rows,
                                        const Eigen::VectorXd& q);

// Joint axis i (0-based) in the base frame: a point on it and its unit direction. Standard DH
// rotates joint i+1 about z_{i} of frame {i}; modified DH rotates joint i about z_i of frame {i}.
struct JointAxis {
  Eigen::Vector3d point;
  Eigen::Vector3d direction;
};
std::vector<JointAxis> DhJointAxes(DhConvention convention, const DhTable& rows,
                                   const Eigen::VectorXd& q);

}  // namespace armbench
