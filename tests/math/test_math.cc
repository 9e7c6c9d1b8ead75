// SPDX-License-Identifier: MIT
// The stateless math of src/math/: sgn, sig^a, sat_N, Sat^a (both papers' nonlinear functions)
// and the synchronization matrix T (controller paper eq. (11)) with the SOFPD+S torque bound
// and gain condition (eq. (21)-(23)).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "math/nonlinear.h"
#include "math/synchronization.h"

namespace armbench::test_math {
namespace {

// ---- Sig / Sat, eq. (13)-(15) -------------------------------------------------------------

// sig^a(x) = sgn(x) |x|^a equals hand values: odd, zero at 0, not saturated at large |x|.
TEST(Nonlinear, SigPowHandValues) {
  EXPECT_EQ(SigPow(0.0, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(SigPow(1.0, 0.5), 1.0);
  EXPECT_DOUBLE_EQ(SigPow(-1.0, 0.5), -1.0);
  EXPECT_NEAR(SigPow(1e-6, 0.5), 1e-3, 1e-15);  // small errors are amplified
  EXPECT_NEAR(SigPow(-1e-6, 0.75), -3.1622776601683795e-05, 1e-18);
  EXPECT_DOUBLE_EQ(SigPow(100.0, 0.5), 10.0);  // not saturated
  EXPECT_DOUBLE_EQ(SigPow(-4.0, 0.5), -2.0);
  EXPECT_DOUBLE_EQ(SigPow(-8.0, 0.75), -std::pow(8.0, 0.75));
}

// Sat^a(x) equals hand values: |x|^a with the sign below 1, sgn(x) from |x| >= 1, continuous there.
TEST(Nonlinear, SatPowHandValues) {
  EXPECT_EQ(SatPow(0.0, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(SatPow(1.0, 0.5), 1.0);  // |x| >= 1 branch: sgn(x)
  EXPECT_DOUBLE_EQ(SatPow(-1.0, 0.5), -1.0);
  EXPECT_DOUBLE_EQ(SatPow(0.25, 0.5), 0.5);
  EXPECT_DOUBLE_EQ(SatPow(-0.25, 0.5), -0.5);
  EXPECT_NEAR(SatPow(1e-6, 0.5), 1e-3, 1e-15);
  EXPECT_DOUBLE_EQ(SatPow(100.0, 0.5), 1.0);  // large errors saturate
  EXPECT_DOUBLE_EQ(SatPow(-1e9, 0.75), -1.0);
  EXPECT_NEAR(SatPow(1.0 - 1e-9, 0.5), 1.0, 1e-9);  // continuous at |x| = 1
}

// sgn, sig^a and sat_N at the edges: sgn(+-0) = 0, odd roots of negatives, tiny arguments keep
// their sign, and sat_N clips exactly at -+N.
TEST(Nonlinear, SgnSigAndSatNAtEdges) {
  EXPECT_EQ(Sgn(0.0), 0.0);
  EXPECT_EQ(Sgn(-0.0), 0.0);
  EXPECT_EQ(Sgn(-3.0), -1.0);
  EXPECT_EQ(Sgn(1e-300), 1.0);
  EXPECT_EQ(SigPow(0.0, 2.0 / 3.0), 0.0);
  EXPECT_EQ(SigPow(0.0, 1.0 / 3.0), 0.0);
  EXPECT_NEAR(SigPow(-8.0, 1.0 / 3.0), -2.0, 1e-15);
  EXPECT_NEAR(SigPow(-8.0, 2.0 / 3.0), -4.0, 1e-14);
  EXPECT_NEAR(SigPow(27.0, 2.0 / 3.0), 9.0, 1e-14);
  EXPECT_EQ(SigPow(-2.5, 1.0), -2.5);
  // sig^a is odd and keeps the sign for tiny arguments (the regime of the discrete sliding mode).
  EXPECT_NEAR(SigPow(-1e-9, 1.0 / 3.0), -1e-3, 1e-15);
  const double N = 10;
  EXPECT_EQ(SatN(0.0, N), 0.0);
  EXPECT_EQ(SatN(N, N), N);
  EXPECT_EQ(SatN(-N, N), -N);
  EXPECT_EQ(SatN(N + 1e-9, N), N);
  EXPECT_EQ(SatN(-N - 5.0, N), -N);
  EXPECT_EQ(SatN(-3.0, N), -3.0);
  EXPECT_EQ(SatN(9.999, N), 9.999);
}

// ---- synchronization matrix and torque bound -----------------------------------------------

// T for three axes (eq. (11)) is exactly [[2,-1,-1],[-1,2,-1],[-1,-1,2]].
TEST(SynchronizationMatrix, ExactEntriesForThreeAxes) {
  Eigen::Matrix3d want;
  want << 2, -1, -1,  //
      -1, 2, -1,      //
      -1, -1, 2;
  EXPECT_EQ(SynchronizationMatrix(3), Eigen::MatrixXd(want));
}

// For two axes both neighbours are the other axis: eq. (11) taken literally gives
// [[2,-2],[-2,2]].
TEST(SynchronizationMatrix, TwoAxesApplyTheFormulaLiterally) {
  // Both neighbours of each axis are the other one: E_1 = 2 e_1 - e_2 - e_2.
  Eigen::Matrix2d want;
  want << 2, -2, -2, 2;
  EXPECT_EQ(SynchronizationMatrix(2), Eigen::MatrixXd(want));
}

// T for six axes is the cyclic band: 2 on the diagonal, -1 for both neighbours, 0 elsewhere.
TEST(SynchronizationMatrix, SixAxesCyclicBand) {
  const Eigen::MatrixXd T = SynchronizationMatrix(6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const int d = (j - i + 6) % 6;
      const double want = d == 0 ? 2.0 : (d == 1 || d == 5) ? -1.0 : 0.0;
      EXPECT_EQ(T(i, j), want) << i << "," << j;
    }
}

// T is symmetric, positive semidefinite with smallest eigenvalue 0 and zero row sums (n = 2, 3, 6).
TEST(SynchronizationMatrix, SymmetricPsdRowsSumToZero) {
  for (int n : {2, 3, 6}) {
    const Eigen::MatrixXd T = SynchronizationMatrix(n);
    EXPECT_EQ((T - T.transpose()).norm(), 0.0) << n;
    const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(T).eigenvalues();
    EXPECT_GE(eig.minCoeff(), -1e-12) << n;
    EXPECT_NEAR(eig.minCoeff(), 0.0, 1e-12) << n;  // e = const is never "out of sync"
    EXPECT_NEAR(T.rowwise().sum().cwiseAbs().maxCoeff(), 0.0, 0.0) << n;
  }
}

// The torque bound (eq. (21)) with the paper's Section 4 gains equals the hand sums to 1e-12, and
// the gain condition (eq. (23)) passes or fails on either side of joint 2's margin.
TEST(TorqueBound, PaperGainsHandComputed) {
  // Section 4: kappa_g = [0, 3.085, 0.990], Kp = diag(10, 6, 6), Kd = diag(14, 6, 6),
  // Ke = diag(8, 8, 8), lambda = 0.2.
  const Eigen::Vector3d kappa(0, 3.085, 0.990), kp(10, 6, 6), kd(14, 6, 6), ke(8, 8, 8);
  const Eigen::VectorXd b = TorqueBound(kappa, kp, kd, ke, 0.2);
  // joint 1: 0 + 10 + 14 + 1.4*8 + 0.2*8 + 0.2*8 = 38.4
  // joint 2: 3.085 + 6 + 6 + 11.2 + 1.6 + 1.6 = 29.485
  // joint 3: 0.990 + 6 + 6 + 11.2 + 1.6 + 1.6 = 27.39
  EXPECT_NEAR(b[0], 38.4, 1e-12);
  EXPECT_NEAR(b[1], 29.485, 1e-12);
  EXPECT_NEAR(b[2], 27.39, 1e-12);
  const Eigen::Vector3d tau_max(50, 30, 30);
  EXPECT_TRUE(GainConditionHolds(kappa, kp, kd, ke, 0.2, tau_max));  // eq. (23)
  // Joint 2 has 0.515 N m to spare: kp_2 = 6.5 passes (29.985), 6.53 fails (30.015).
  EXPECT_TRUE(GainConditionHolds(kappa, Eigen::Vector3d(10, 6.5, 6), kd, ke, 0.2, tau_max));
  EXPECT_FALSE(GainConditionHolds(kappa, Eigen::Vector3d(10, 6.53, 6), kd, ke, 0.2, tau_max));
  EXPECT_FALSE(GainConditionHolds(kappa, kp, kd, ke, 0.3, tau_max));  // 3.085+12+8*1.6+8*.6
}

// Each joint's bound uses its own ke and its two cyclic neighbours' ke (n = 3; n = 2: the other
// joint twice).
TEST(TorqueBound, NeighboursAreCyclicAndPerJoint) {
  // Different ke per joint: joint 1's neighbours are joints 2 and 3 (= n).
  const Eigen::Vector3d zero(0, 0, 0), ke(1, 2, 4);
  const Eigen::VectorXd b = TorqueBound(zero, zero, zero, ke, 0.5);
  EXPECT_NEAR(b[0], 2 * 1 + 0.5 * 4 + 0.5 * 2, 1e-15);
  EXPECT_NEAR(b[1], 2 * 2 + 0.5 * 1 + 0.5 * 4, 1e-15);
  EXPECT_NEAR(b[2], 2 * 4 + 0.5 * 2 + 0.5 * 1, 1e-15);
  // n = 2: both neighbours are the other joint.
  const Eigen::VectorXd b2 = TorqueBound(Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 0),
                                         Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 2), 0.5);
  EXPECT_NEAR(b2[0], 4.0, 1e-15);
  EXPECT_NEAR(b2[1], 5.0, 1e-15);
}

// Lemma 3's bound (eq. (21)) equals the absolute row sum of (I + lambda T)^T Ke, the attained
// maximum over |s_j| <= 1, to 1e-12 for n = 2, 3, 6 and unequal gains.
TEST(TorqueBound, Lemma3IsTightRowBound) {
  // max over |s_j| <= 1 of |((I + lambda T)^T Ke s)_i| is the absolute row sum; eq. (21) must
  // equal it (it is attained by a sign pattern), for n = 2, 3, 6 and unequal gains.
  for (int n : {2, 3, 6}) {
    Eigen::VectorXd ke(n);
    for (int i = 0; i < n; ++i) ke[i] = 1.0 + 0.7 * i;
    const double lambda = 0.35;
    const Eigen::MatrixXd C = Eigen::MatrixXd::Identity(n, n) + lambda * SynchronizationMatrix(n);
    const Eigen::MatrixXd M = C.transpose() * ke.asDiagonal();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    const Eigen::VectorXd b = TorqueBound(zero, zero, zero, ke, lambda);
    for (int i = 0; i < n; ++i) EXPECT_NEAR(b[i], M.row(i).cwiseAbs().sum(), 1e-12) << n;
  }
}

}  // namespace
}  // namespace armbench::test_math
