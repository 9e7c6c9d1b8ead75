// SPDX-License-Identifier: MIT
// PD+ : joint-space PD with model gravity compensation, the engine's reference controller.
//   tau = G(q) - Kp (q - q_ref) - Kd (v - qd_ref)                   (feedforward = false)
//   tau = M(q) qdd_ref + C(q, qd_ref) qd_ref + G(q) + f(qd_ref)
//         - Kp (q - q_ref) - Kd (v - qd_ref)                        (feedforward = true)
// q is the measured angle. The velocity v is the low-passed finite difference of the measured
// angle (math/filtered_difference.h), as a real drive without a tachometer computes it.
#include <cmath>

#include "controllers/controller.h"
#include "math/filtered_difference.h"

namespace armbench {
namespace {

class PdGravity final : public Controller {
 public:
  PdGravity(PluginSetup setup, const ParamValues& p)
      : nominal_(std::move(setup.nominal)),
        kp_(p.Vector("kp")),
        kd_(p.Vector("kd")),
        feedforward_(p.Bool("feedforward")),
        velocity_(setup.n, setup.dt, p.Number("velocity_cutoff_hz")) {
    const int n = setup.n;
    model_tau_.setZero(n);
    M_.setZero(n, n);
    work_.setZero(n);
  }

  void Reset(const Eigen::VectorXd& q0) override { velocity_.Reset(q0); }

  UpdateStatus Update(const ControlInput& in, Eigen::Ref<Eigen::VectorXd> tau) override {
    const Eigen::VectorXd& q = *in.q_meas;
    const Eigen::VectorXd& v = velocity_.Update(q);
    if (feedforward_) {
      nominal_->Bias(q, *in.qd_ref, model_tau_);
      nominal_->MassMatrix(q, M_);
      model_tau_.noalias() += M_ * (*in.qdd_ref);
      nominal_->Friction(*in.qd_ref, work_);
      model_tau_ += work_;
    } else {
      nominal_->Gravity(q, model_tau_);
    }
    tau = model_tau_ - kp_.cwiseProduct(q - *in.q_ref) - kd_.cwiseProduct(v - *in.qd_ref);
    return UpdateStatus::Ok();
  }

  std::vector<std::string> SignalNames() const override { return {"v"}; }
  const Eigen::VectorXd& Signal(int) const override { return velocity_.velocity(); }

 private:
  std::unique_ptr<NominalDynamics> nominal_;
  Eigen::VectorXd kp_, kd_;
  bool feedforward_;
  FilteredDifference velocity_;
  Eigen::VectorXd model_tau_, work_;
  Eigen::MatrixXd M_;
};

std::vector<ParamSpec> PdGravityParams() {
  return {
      {"kp", ParamKind::kVector, 100.0, ParamRule::kPositive, "proportional gain Kp [N m/rad]"},
      {"kd", ParamKind::kVector, 10.0, ParamRule::kNonNegative, "derivative gain Kd [N m s/rad]"},
      {"feedforward", ParamKind::kBool, true, ParamRule::kAny,
       "add the nominal inverse dynamics of the reference (M qdd_ref + C qd_ref + G + f)"},
      {"velocity_cutoff_hz", ParamKind::kNumber, 50.0, ParamRule::kPositive,
       "cut-off of the low-pass on the finite-difference velocity [Hz]"},
  };
}

}  // namespace

const ControllerInfo& PdGravityInfo() {
  static const ControllerInfo info{
      "pd_gravity",
      "PD+ : joint PD on measured angles plus model gravity (and optional feedforward)",
      &PdGravityParams, [](PluginSetup s, const ParamValues& p) -> std::unique_ptr<Controller> {
        return std::make_unique<PdGravity>(std::move(s), p);
      }};
  return info;
}

}  // namespace armbench
