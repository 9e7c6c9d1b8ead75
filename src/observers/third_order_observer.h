// SPDX-License-Identifier: MIT
// The shared math of the observer paper's two third-order torque observers, which differ only
// in the output-injection terms. On system (3),
//   theta1 = q,  theta2 = qd,  theta3 = M^-1(theta1) tau,
//   theta1' = theta2,  theta2' = theta3 + g(theta1, theta2),
//   g(theta1, theta2) = -M^-1(theta1) (C(theta1, theta2) theta2 + G(theta1) + f(theta2))  (A.2),
// both observers read (per joint i, e1 = theta1 - th1~, theta1 := the measured angle)
//   th1~' = th2~ + k1 phi1(e1)
//   th2~' = th3~ + g(sat_N(th1~), sat_N(th2~)) + k2 phi2(e1)
//   th3~' = k3 phi3(e1)
// with (phi1, phi2, phi3) = (sig^{2/3}, sig^{1/3}, sgn) for the third-order super-twisting
// sliding-mode observer, eq. (5), and phi = identity for the linear observer, eq. (40)
// (Remark 3: eq. (5) with every exponent set to 1). The PDF extraction prints the first line
// of eq. (5) as "th1~ = ..."; it is the derivative th1~' (the error system eq. (7) starts with
// e1' = e2 - k1 sig^{2/3}(e1)).
//
// Discretisation: explicit (forward) Euler at the sample period Ts = PluginSetup::dt, every
// right-hand side evaluated at the old state x_k and the new measurement q_k:
//   x_{k+1} = x_k + Ts F(x_k, q_k).
// For the linear observer this is stable at the paper's gains (section 4.2) and 1 kHz: the
// error matrix I + Ts A, A = [-k1 1 0; -k2 0 1; -k3 0 0], has eigenvalues 1 + Ts s_i with
// s_i the roots of s^3 + k1 s^2 + k2 s + k3 = -86.03, -156.98 +- 261.43j [1/s], so
// |1 + Ts s_i| = 0.914, 0.883, 0.883 < 1 (an exact ZOH discretisation would give 0.918,
// 0.855, 0.855); tests/observers/test_observers.cc recomputes these numbers.
//
// Output: tau_hat = M(sat_N(th1~_k)) th3~_{k+1}, qd_hat = th2~_{k+1}. M is taken at the point
// where g was evaluated in the same step, because mj_crb has already been run there for g
// (one CRB per tick instead of two). Since theta3 = M^-1(theta1) tau, the exact inverse is
// tau = M(theta1) theta3; M(sat_N(th1~)) differs from M(theta1) by at most
// |dM/dq| |theta1 - th1~| (the observer starts at th1~ = q_meas0 and, for eq. (5), e1 chatters
// at ~(k1 Ts / 2)^3 = 1.6e-5 rad once converged), far below the torque-estimation error itself, and
// it keeps tau_hat a function of the observer state alone (no direct feed-through of sensor noise).
// sat_N only changes anything when |th1~_i| > N or |th2~_i| > N (Assumption 1: the true
// angles and velocities stay inside N; the paper's N = 10 rad, rad/s).
//
// Initial state (Reset): th1~ = q_meas0, th2~ = 0, th3~ = 0, tau_hat = 0.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "observers/observer.h"

namespace armbench {

enum class Injection {
  kSuperTwisting,  // eq. (5): k1 sig^{2/3}(e1), k2 sig^{1/3}(e1), k3 sgn(e1)
  kLinear,         // eq. (40): k1 e1, k2 e1, k3 e1
};

struct ThirdOrderGains {
  Eigen::VectorXd k1, k2, k3;  // per joint, > 0
  double n_sat = 10;           // N of sat_N, Definition 2
};

// The parameter list of both observers (defaults differ) and the gains read from it.
std::vector<ParamSpec> ThirdOrderParams(double k1, double k2, double k3, double n_sat);
ThirdOrderGains ThirdOrderGainsFrom(const ParamValues& params);

// Refuses (InputError naming the gains and the bound on k3) linear-observer gains of joint i
// whose explicit-Euler error dynamics at period dt are unstable.
void CheckLinearErrorStable(const ThirdOrderGains& gains, int i, double dt);

class ThirdOrderObserver final : public Observer {
 public:
  ThirdOrderObserver(PluginSetup setup, Injection injection, ThirdOrderGains gains);

  void Reset(const Eigen::VectorXd& q_meas0) override;
  UpdateStatus Update(const ObserverInput& in) override;
  const Eigen::VectorXd& TauHat() const override { return tau_hat_; }
  const Eigen::VectorXd& QdHat() const override { return theta2_; }

 private:
  std::unique_ptr<NominalDynamics> nominal_;
  double dt_;
  Injection injection_;
  ThirdOrderGains gains_;
  // Observer state th1~, th2~, th3~ and the output.
  Eigen::VectorXd theta1_, theta2_, theta3_, tau_hat_;
  // Scratch: sat_N(th1~), sat_N(th2~), g(.,.) and M(.) at those.
  Eigen::VectorXd sat1_, sat2_, g_;
  Eigen::MatrixXd M_;
};

}  // namespace armbench
