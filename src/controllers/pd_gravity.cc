// PD+ : joint-space PD with model gravity compensation, the engine's reference controller.
//   tau = G(q) - Kp (q - q_ref) - Kd (v - qd_ref)                   (feedforward = false)
//   tau = M(q) qdd_ref + C(q, qd_ref) qd_ref + G(q) + f(qd_ref)
//         - Kp (q - q_ref) - Kd (v - qd_ref)                        (feedforward = true)
// q is the measured angle. The velocity v is the finite difference of the measured angle
// through a first-order low-pass (a "dirty derivative"), as a real drive without a tachometer
// computes it: v_k = v_{k-1} + beta ((q_k - q_{k-1}) / dt - v_{k-1}),
// beta = dt w / (1 + dt w), w = 2 pi velocity_cutoff_hz (backward-Euler discretisation).
#include <cmath>

#include "controllers/controller.h"

namespace armbench {
namespace {

class PdGravity final : public Controller {
 public:
  PdGravity(PluginSetup setup, const ParamValues& p)
      : nominal_(std::move(setup.nominal)),
        dt_(setup.dt),
        kp_(p.Vector("kp")),
        kd_(p.Vector("kd")),
        feedforward_(p.Bool("feedforward")) {
    const double w = 2.0 * M_PI * p.Number("velocity_cutoff_hz");
    beta_ = dt_ * w / (1.0 + dt_ * w);
    const int n = setup.n;
    q_prev_.setZero(n);
    v_.setZero(n);
    model_tau_.setZero(n);
    M_.setZero(n, n);
    work_.setZero(n);
  }

  void Reset(const Eigen::VectorXd& q0) override {
    q_prev_ = q0;
    v_.setZero();
  }

  void Update(const ControlInput& in, Eigen::Ref<Eigen::VectorXd> tau) override {
    const Eigen::VectorXd& q = *in.q_meas;
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      const double fd = (q[i] - q_prev_[i]) / dt_;
      v_[i] += beta_ * (fd - v_[i]);
    }
    q_prev_ = q;
    if (feedforward_) {
      nominal_->Bias(q, *in.qd_ref, model_tau_);
      nominal_->MassMatrix(q, M_);
      model_tau_.noalias() += M_ * (*in.qdd_ref);
      nominal_->Friction(*in.qd_ref, work_);
      model_tau_ += work_;
    } else {
      nominal_->Gravity(q, model_tau_);
    }
    tau = model_tau_ - kp_.cwiseProduct(q - *in.q_ref) - kd_.cwiseProduct(v_ - *in.qd_ref);
  }

  std::vector<std::string> SignalNames() const override { return {"v"}; }
  const Eigen::VectorXd& Signal(int) const override { return v_; }

 private:
  std::unique_ptr<NominalDynamics> nominal_;
  double dt_, beta_ = 1;
  Eigen::VectorXd kp_, kd_;
  bool feedforward_;
  Eigen::VectorXd q_prev_, v_, model_tau_, work_;
  Eigen::MatrixXd M_;
};

std::vector<ParamSpec> Params() {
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
      "PD+ : joint PD on measured angles plus model gravity (and optional feedforward)", &Params,
      [](PluginSetup s, const ParamValues& p) -> std::unique_ptr<Controller> {
        return std::make_unique<PdGravity>(std::move(s), p);
      }};
  return info;
}

}  // namespace armbench
