// SPDX-License-Identifier: MIT
#include "controllers/output_feedback_pd.h"

#include "core/error.h"
#include "math/synchronization.h"

namespace armbench {

OutputFeedbackPd::OutputFeedbackPd(PluginSetup setup, OutputFeedbackPdLaw law)
    : nominal_(std::move(setup.nominal)), law_(std::move(law)), dt_(setup.dt) {
  const int n = setup.n;
  ARMBENCH_DEMAND(nominal_ && nominal_->n() == n && dt_ > 0);
  ARMBENCH_DEMAND(law_.kp.size() == n && law_.kd.size() == n && law_.A.size() == n &&
                  law_.B.size() == n);
  if (law_.synchronized && n < 2)
    throw InputError(
        "controller: the synchronization term (eq. (11)) needs at least 2 joints, "
        "the arm has " +
        std::to_string(n));
  if (!law_.synchronized) {
    law_.lambda = 0.0;  // SOFPD+ / SOPD+: Remark 6, lambda = 0 and Ke = 0
    law_.ke = Eigen::VectorXd::Zero(n);
  }
  ARMBENCH_DEMAND(law_.ke.size() == n);
  qc_.setZero(n);
  v_.setZero(n);
  e_.setZero(n);
  E_.setZero(n);
  eps_.setZero(n);
  f_eps_.setZero(n);
  g_.setZero(n);
  signal_names_ = {"v"};
  signals_ = {&v_};
  if (law_.synchronized) {
    signal_names_.push_back("eps");
    signals_.push_back(&eps_);
  }
  if (n >= 2) {
    T_ = SynchronizationMatrix(n);                                   // eq. (11)
    coupling_ = Eigen::MatrixXd::Identity(n, n) + law_.lambda * T_;  // eq. (12)
    coupling_t_ke_ = coupling_.transpose() * law_.ke.asDiagonal();   // eq. (16)
    signal_names_.push_back("E");
    signals_.push_back(&E_);
  }
}

void OutputFeedbackPd::Reset(const Eigen::VectorXd& q_meas0) {
  ARMBENCH_DEMAND(q_meas0.size() == qc_.size());
  qc_.setZero();  // section 4: controller initial conditions zero, so v(0) = B q(0)
  v_ = law_.B.cwiseProduct(q_meas0);
  e_.setZero();
  E_.setZero();
  eps_.setZero();
}

void OutputFeedbackPd::SetFilterState(const Eigen::VectorXd& qc) {
  ARMBENCH_DEMAND(qc.size() == qc_.size());
  qc_ = qc;
}

UpdateStatus OutputFeedbackPd::Update(const ControlInput& in, Eigen::Ref<Eigen::VectorXd> tau) {
  const Eigen::VectorXd& q = *in.q_meas;
  const Eigen::VectorXd& q_d = *in.q_ref;  // constant set-point: regulation, not tracking
  const Eigen::Index n = q.size();
  ARMBENCH_DEMAND(n == qc_.size() && q_d.size() == n && tau.size() == n);
  const Shape& F = law_.feedback;
  const Shape& Phi = law_.filter;
  nominal_->Gravity(q, g_);  // g(q) of the controller's model at the measured angle
  for (Eigen::Index i = 0; i < n; ++i) {
    e_[i] = q[i] - q_d[i];              // e = q - q_d
    v_[i] = qc_[i] + law_.B[i] * q[i];  // eq. (17)
    tau[i] = g_[i] - law_.kp[i] * F(e_[i]) - law_.kd[i] * F(v_[i]);
  }
  if (n >= 2) E_.noalias() = T_ * e_;  // E = T e, eq. (11) (logged for every law)
  if (law_.synchronized) {
    eps_.noalias() = coupling_ * e_;  // eq. (12)
    for (Eigen::Index i = 0; i < n; ++i) f_eps_[i] = F(eps_[i]);
    tau.noalias() -= coupling_t_ke_ * f_eps_;  // eq. (16): -(I + lambda T)^T Ke F(eps)
  }
  // Explicit Euler step of eq. (18) (or (38)/(41)/(43)) with the v of this tick:
  // q_c,k+1 = q_c,k - dt A Phi(q_c,k + B q_k).
  for (Eigen::Index i = 0; i < n; ++i) qc_[i] -= dt_ * law_.A[i] * Phi(v_[i]);
  return UpdateStatus::Ok();
}

std::vector<std::string> OutputFeedbackPd::SignalNames() const { return signal_names_; }

const Eigen::VectorXd& OutputFeedbackPd::Signal(int k) const {
  ARMBENCH_DEMAND(k >= 0 && k < static_cast<int>(signals_.size()));
  return *signals_[k];
}

namespace ofpd_params {

ParamSpec Kp() {
  return {"kp", ParamKind::kVector, nlohmann::json::array({10.0, 6.0, 6.0}), ParamRule::kPositive,
          "proportional gain Kp [N m]; default is the paper's 3-DOF value, give it on other arms"};
}
ParamSpec Kd() {
  return {"kd", ParamKind::kVector, nlohmann::json::array({14.0, 6.0, 6.0}), ParamRule::kPositive,
          "derivative gain Kd [N m]; default is the paper's 3-DOF value, give it on other arms"};
}
ParamSpec Ke() {
  return {"ke", ParamKind::kVector, 8.0, ParamRule::kPositive,
          "synchronization gain Ke [N m], eq. (16)"};
}
ParamSpec FilterA() {
  return {"A", ParamKind::kVector, 100.0, ParamRule::kPositive,
          "filter gain A [1/s], q_c' = -A Phi(q_c + B q)"};
}
ParamSpec FilterB() {
  return {"B", ParamKind::kVector, 20.0, ParamRule::kPositive,
          "filter gain B [1/s], v = q_c + B q"};
}
ParamSpec Lambda() {
  return {"lambda", ParamKind::kNumber, 0.2, ParamRule::kNonNegative,
          "synchronization constant lambda, eps = (I + lambda T) e, eq. (12)"};
}
ParamSpec A1() {
  return {"a1", ParamKind::kNumber, 0.5, ParamRule::kOpenUnit,
          "exponent alpha1 of Sat^a1 in the feedback, 0 < a1 < 1"};
}
ParamSpec A2() {
  return {"a2",
          ParamKind::kNumber,
          nullptr,
          ParamRule::kUnitInterval,
          "filter exponent alpha2; absent -> (a1 + 1) / 2 as the paper requires",
          {},
          true};
}
ParamSpec Filter() {
  return {"filter",
          ParamKind::kString,
          "sig",
          ParamRule::kAny,
          "filter nonlinearity: sig = Sig^a2 (eq. 18), sat = Sat^a2 (Remark 2, eq. 38)",
          {"sig", "sat"}};
}

}  // namespace ofpd_params

std::optional<Eigen::VectorXd> OutputFeedbackPd::TorqueBound(const Eigen::VectorXd& kappa_g) const {
  if (law_.feedback.kind != Shape::kSat && law_.feedback.kind != Shape::kTanh) return std::nullopt;
  // ke = 0 and lambda = 0 for the laws without the synchronization term (GainsFromParams).
  return armbench::TorqueBound(kappa_g, law_.kp, law_.kd, law_.ke, law_.lambda);
}

OutputFeedbackPdLaw GainsFromParams(const ParamValues& p, bool synchronized) {
  OutputFeedbackPdLaw law;
  law.kp = p.Vector("kp");
  law.kd = p.Vector("kd");
  law.A = p.Vector("A");
  law.B = p.Vector("B");
  law.synchronized = synchronized;
  if (synchronized) {
    law.ke = p.Vector("ke");
    law.lambda = p.Number("lambda");
  } else {
    law.ke = Eigen::VectorXd::Zero(law.kp.size());
  }
  return law;
}

double FilterExponent(const ParamValues& p) {
  return p.Has("a2") ? p.Number("a2") : (p.Number("a1") + 1.0) / 2.0;
}

Shape FiniteTimeFilter(const ParamValues& p) {
  const Shape::Kind kind = p.String("filter") == "sat" ? Shape::kSat : Shape::kSig;
  return {kind, FilterExponent(p)};
}

}  // namespace armbench
