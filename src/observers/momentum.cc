// SPDX-License-Identifier: MIT
// `momentum`: the generalized-momentum observer (De Luca & Mattone 2003; De Luca, Albu-Schaeffer,
// Haddadin, Hirzinger 2006), the classic angle-and-torque residual, as a third comparison.
//   p = M(q) qd,   M_dot = C + C^T  =>  p' = tau + C^T(q, qd) qd - G(q) - f(qd),
//   r(t) = K_O [p(t) - p(0) - int_0^t (tau_known + C^T qd - G - f + r) ds],
// so r' = K_O (tau - tau_known - r): r follows the unknown torque through a first-order lag
// with time constant 1/K_O.
//   use_tau_cmd = false: tau_known = 0, r estimates the whole joint torque, tau_hat = r (the
//     fair comparison with stsmo/linear, which see the angles only).
//   use_tau_cmd = true: tau_known = ObserverInput::tau_applied (the actuator torque applied over
//     the last period, after clamping: what the drive's current loop knows; the parameter keeps
//     its historical name), r estimates the rest (friction, contact: the collision-detection
//     residual), tau_hat = tau_applied + r.
// Velocity: the observer has no tachometer. qd is the finite difference of the measured angle
// through a first-order low-pass (as in controllers/pd_gravity.cc, backward Euler):
//   v_k = v_{k-1} + beta ((q_k - q_{k-1}) / Ts - v_{k-1}),  beta = Ts w / (1 + Ts w),
//   w = 2 pi velocity_cutoff_hz. qd_hat = v.
// C^T qd without the C matrix: C^T qd = M_dot qd - C qd, with M_dot qd = (M_k - M_{k-1}) v_k / Ts
// (finite difference of M over one sample) and C qd + G = nominal->Bias(q, v) (qfrc_bias), so
// the integrand is tau_known + M_dot v - Bias(q, v) - f(v) + r.
// Discretisation: rectangle rule, the r inside the integral taken from the previous sample:
//   I_k = I_{k-1} + Ts (tau_known_k + M_dot_k v_k - Bias(q_k, v_k) - f(v_k) + r_{k-1}),
//   r_k = K_O (p_k - p_0 - I_k),
// which gives r_k = (1 - K_O Ts) r_{k-1} + K_O [(p_k - p_{k-1}) - Ts (...)]: a pole at
// 1 - K_O Ts, so K_O Ts < 1 is demanded at load time (no sign-alternating residual).
// Default K_O = 100 1/s: time constant 10 ms (bandwidth 16 Hz), similar to the bandwidth of the
// paper's linear observer (poles at 86 and 157 +- 261j rad/s); K_O Ts = 0.1 at 1 kHz keeps the
// discrete lag close to the continuous one; a larger K_O passes more of the finite-difference
// velocity noise (r contains K_O M v). The 50 Hz velocity filter (314 rad/s, 3.2 ms lag) is
// faster than the residual, so the residual lag 1/K_O dominates.
// Initial state (Reset): q_{-1} = q_meas0, v = 0, p_0 = M(q_meas0) 0 = 0, I = 0, r = 0.
#include <cmath>
#include <string>

#include "core/error.h"
#include "math/filtered_difference.h"
#include "observers/observer.h"

namespace armbench {
namespace {

class MomentumObserver final : public Observer {
 public:
  MomentumObserver(PluginSetup setup, const ParamValues& p)
      : nominal_(std::move(setup.nominal)),
        dt_(setup.dt),
        k_o_(p.Vector("K_O")),
        use_tau_cmd_(p.Bool("use_tau_cmd")),
        velocity_(setup.n, setup.dt, p.Number("velocity_cutoff_hz")) {
    const int n = setup.n;
    ARMBENCH_DEMAND(nominal_ && nominal_->n() == n && dt_ > 0 && k_o_.size() == n);
    for (int i = 0; i < n; ++i)
      if (!(k_o_[i] * dt_ < 1.0))
        throw InputError("momentum observer: K_O[" + std::to_string(i) +
                         "] * dt = " + std::to_string(k_o_[i] * dt_) +
                         " must be < 1 (discrete residual pole 1 - K_O dt)");
    p_.setZero(n);
    p0_.setZero(n);
    integral_.setZero(n);
    r_.setZero(n);
    tau_hat_.setZero(n);
    bias_.setZero(n);
    friction_.setZero(n);
    mdot_v_.setZero(n);
    M_.setZero(n, n);
    M_prev_.setZero(n, n);
  }

  void Reset(const Eigen::VectorXd& q0) override {
    ARMBENCH_DEMAND(q0.size() == p0_.size());
    velocity_.Reset(q0);
    nominal_->MassMatrix(q0, M_prev_);
    p0_.noalias() = M_prev_ * velocity_.velocity();
    integral_.setZero();
    r_.setZero();
    tau_hat_.setZero();
  }

  UpdateStatus Update(const ObserverInput& in) override {
    const Eigen::VectorXd& q = *in.q_meas;
    ARMBENCH_DEMAND(q.size() == p0_.size());
    ARMBENCH_DEMAND(!use_tau_cmd_ || (in.tau_applied && in.tau_applied->size() == q.size()));
    const Eigen::VectorXd& v_ = velocity_.Update(q);
    nominal_->MassMatrix(q, M_);
    p_.noalias() = M_ * v_;
    M_prev_ -= M_;  // M_prev_ := M_{k-1} - M_k
    mdot_v_.noalias() = M_prev_ * v_;
    mdot_v_ *= -1.0 / dt_;  // (M_k - M_{k-1}) v_k / Ts
    nominal_->Bias(q, v_, bias_);
    nominal_->Friction(v_, friction_);
    integral_ += dt_ * (mdot_v_ - bias_ - friction_ + r_);
    if (use_tau_cmd_) integral_ += dt_ * (*in.tau_applied);
    r_ = k_o_.cwiseProduct(p_ - p0_ - integral_);
    M_prev_ = M_;
    tau_hat_ = r_;
    if (use_tau_cmd_) tau_hat_ += *in.tau_applied;
    return UpdateStatus::Ok();
  }

  const Eigen::VectorXd& TauHat() const override { return tau_hat_; }
  const Eigen::VectorXd& QdHat() const override { return velocity_.velocity(); }
  // Told tau_cmd, r is the collision-detection residual (r' = K_O (tau_ext - r)); without it r
  // estimates the whole joint torque and the observer is a total-torque one.
  const Eigen::VectorXd* ExternalTorqueResidual() const override {
    return use_tau_cmd_ ? &r_ : nullptr;
  }

 private:
  std::unique_ptr<NominalDynamics> nominal_;
  double dt_;
  Eigen::VectorXd k_o_;
  bool use_tau_cmd_;
  FilteredDifference velocity_;
  Eigen::VectorXd p_, p0_, integral_, r_, tau_hat_, bias_, friction_, mdot_v_;
  Eigen::MatrixXd M_, M_prev_;
};

std::vector<ParamSpec> MomentumParams() {
  return {
      {"K_O", ParamKind::kVector, 100.0, ParamRule::kPositive,
       "residual gain K_O [1/s] (time constant 1/K_O; K_O * dt must be < 1)"},
      {"velocity_cutoff_hz", ParamKind::kNumber, 50.0, ParamRule::kPositive,
       "cut-off of the low-pass on the finite-difference velocity [Hz]"},
      {"use_tau_cmd", ParamKind::kBool, false, ParamRule::kAny,
       "false: estimate the whole joint torque from angles only; true: also read the actuator "
       "torque applied (after clamping), estimate the rest and report applied + r"},
  };
}

}  // namespace

const ObserverInfo& MomentumObserverInfo() {
  static const ObserverInfo info{
      "momentum",
      "generalized-momentum observer (De Luca et al.), first-order residual, FD velocity",
      &MomentumParams, [](PluginSetup s, const ParamValues& p) -> std::unique_ptr<Observer> {
        return std::make_unique<MomentumObserver>(std::move(s), p);
      }};
  return info;
}

}  // namespace armbench
