#include "observers/third_order_observer.h"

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

ThirdOrderObserver::ThirdOrderObserver(PluginSetup setup, Injection injection,
                                       ThirdOrderGains gains)
    : nominal_(std::move(setup.nominal)),
      dt_(setup.dt),
      injection_(injection),
      gains_(std::move(gains)) {
  const int n = setup.n;
  ARMBENCH_DEMAND(nominal_ && nominal_->n() == n && dt_ > 0);
  ARMBENCH_DEMAND(gains_.k1.size() == n && gains_.k2.size() == n && gains_.k3.size() == n);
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
