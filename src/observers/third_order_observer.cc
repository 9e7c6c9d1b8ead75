// SPDX-License-Identifier: MIT
#include "observers/third_order_observer.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "core/error.h"
#include "math/nonlinear.h"

namespace armbench {

std::vector<ParamSpec> ThirdOrderParams(double k1, double k2, double k3, double n_sat) {
  return {
      {"k1", ParamKind::kVector, k1, ParamRule::kPositive, "gain k1 (th1~ injection)"},
      {"k2", ParamKind::kVector, k2, ParamRule::kPositive, "gain k2 (th2~ injection)"},
      {"k3", ParamKind::kVector, k3, ParamRule::kPositive, "gain k3 (th3~ injection)"},
      {"N", ParamKind::kNumber, n_sat, ParamRule::kPositive,
       "bound N of sat_N applied to th1~ [rad] and th2~ [rad/s] inside g (Definition 2)"},
  };
}

ThirdOrderGains ThirdOrderGainsFrom(const ParamValues& params) {
  return {params.Vector("k1"), params.Vector("k2"), params.Vector("k3"), params.Number("N")};
}

namespace {

// Largest |eigenvalue| of the explicit-Euler error matrix I + dt A, A = [-k1 1 0; -k2 0 1;
// -k3 0 0]: the linear observer's estimation error evolves as e_{k+1} = (I + dt A) e_k (when
// the nominal model is the plant's), so it converges only when this is < 1.
double EulerErrorRadius(double k1, double k2, double k3, double dt) {
  Eigen::Matrix3d a;
  a << 1 - dt * k1, dt, 0, -dt * k2, 1, dt, -dt * k3, 0, 1;
  if (!a.allFinite()) return HUGE_VAL;
  return Eigen::EigenSolver<Eigen::Matrix3d>(a, false).eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace

void CheckLinearErrorStable(const ThirdOrderGains& g, int i, double dt) {
  const double k1 = g.k1[i], k2 = g.k2[i], k3 = g.k3[i];
  const double radius = EulerErrorRadius(k1, k2, k3, dt);
  if (radius < 1) return;
  // The stable k3 (k1, k2 held) form an interval from 0 (Jury's conditions are linear and
  // quadratic in k3); bisect for its upper end when a small k3 is stable.
  std::string bound;
  double lo = 1e-12 * k2, hi = k3;
  char buf[400];
  if (EulerErrorRadius(k1, k2, lo, dt) < 1) {
    for (int it = 0; it < 200; ++it) {
      const double mid = std::sqrt(lo * hi);
      (EulerErrorRadius(k1, k2, mid, dt) < 1 ? lo : hi) = mid;
    }
    std::snprintf(buf, sizeof(buf), "k3[%d] must be < %.4g with these k1 and k2", i, lo);
  } else {
    std::snprintf(buf, sizeof(buf),
                  "no k3 > 0 is stable with these k1 and k2; lower k1[%d] or k2[%d]", i, i);
  }
  bound = buf;
  std::snprintf(buf, sizeof(buf),
                "linear observer: gains k1[%d] = %.6g, k2[%d] = %.6g, k3[%d] = %.6g give unstable "
                "discrete error dynamics at dt = %.6g s (explicit Euler: largest |eigenvalue| of "
                "I + dt A is %.6g, must be < 1); ",
                i, k1, i, k2, i, k3, dt, radius);
  throw InputError(buf + bound);
}

ThirdOrderObserver::ThirdOrderObserver(PluginSetup setup, Injection injection,
                                       ThirdOrderGains gains)
    : nominal_(std::move(setup.nominal)),
      dt_(setup.dt),
      injection_(injection),
      gains_(std::move(gains)) {
  const int n = setup.n;
  ARMBENCH_DEMAND(nominal_ && nominal_->n() == n && dt_ > 0);
  ARMBENCH_DEMAND(gains_.k1.size() == n && gains_.k2.size() == n && gains_.k3.size() == n);
  if (injection_ == Injection::kLinear)
    for (int i = 0; i < n; ++i) CheckLinearErrorStable(gains_, i, dt_);
  theta1_.setZero(n);
  theta2_.setZero(n);
  theta3_.setZero(n);
  tau_hat_.setZero(n);
  sat1_.setZero(n);
  sat2_.setZero(n);
  g_.setZero(n);
  M_.setZero(n, n);
}

void ThirdOrderObserver::Reset(const Eigen::VectorXd& q_meas0) {
  ARMBENCH_DEMAND(q_meas0.size() == theta1_.size());
  theta1_ = q_meas0;
  theta2_.setZero();
  theta3_.setZero();
  tau_hat_.setZero();
}

UpdateStatus ThirdOrderObserver::Update(const ObserverInput& in) {
  const Eigen::VectorXd& q = *in.q_meas;  // theta1 of eq. (3)
  ARMBENCH_DEMAND(q.size() == theta1_.size());
  const double N = gains_.n_sat;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    sat1_[i] = SatN(theta1_[i], N);
    sat2_[i] = SatN(theta2_[i], N);
  }
  // g(sat_N(th1~), sat_N(th2~)) of eq. (A.2) and M at the same angle, one CRB.
  nominal_->FreeAcceleration(sat1_, sat2_, g_, &M_);
  const bool st = injection_ == Injection::kSuperTwisting;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double e1 = q[i] - theta1_[i];
    const double phi1 = st ? SigPow(e1, 2.0 / 3.0) : e1;
    const double phi2 = st ? SigPow(e1, 1.0 / 3.0) : e1;
    const double phi3 = st ? Sgn(e1) : e1;
    // Explicit Euler, eq. (5) / (40). The updates run in this order so that each line still
    // reads the old value of the state it uses (th1 uses th2_k, th2 uses th3_k).
    theta1_[i] += dt_ * (theta2_[i] + gains_.k1[i] * phi1);
    theta2_[i] += dt_ * (theta3_[i] + g_[i] + gains_.k2[i] * phi2);
    theta3_[i] += dt_ * (gains_.k3[i] * phi3);
  }
  tau_hat_.noalias() = M_ * theta3_;  // tau = M(theta1) theta3, M at sat_N(th1~_k)
  return UpdateStatus::Ok();
}

}  // namespace armbench
