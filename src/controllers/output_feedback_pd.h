// SPDX-License-Identifier: MIT
// The common law of the controller paper's five position regulators (Wang, Ji, Zhai 2023):
//
//   tau  = g(q) - Kp F(e) - Kd F(v) - (I + lambda T)^T Ke F(eps)  (16), (39), (40), (42), (44)
//   e    = q - q_d,  eps = (I + lambda T) e,  E = T e             (11), (12)
//   v    = q_c + B q                                              (17)
//   q_c' = -A Phi(q_c + B q)                                      (18), (38), (41), (43)
//
// F shapes the feedback (Sat^a1 for the finite-time family, identity for LOPD+S, Tanh for the
// Loria-type laws) and Phi shapes the filter (Sig^a2 in eq. (18), Sat^a2 in Remark 2 / eq. (38),
// identity in eq. (41), Tanh in eq. (43)). Each registered controller (sofpd_s.cc, sofpd.cc,
// lopd_s.cc, sopd.cc, sopd_s.cc) only declares its parameters and picks F, Phi and whether the
// synchronization term is present.
//
// Output feedback: only the measured angle q (ControlInput::q_meas) and the constant set-point
// q_d (ControlInput::q_ref) are read; v is the filter's velocity estimate. g(q) is the gravity
// of the controller's own nominal model at the measured angle.
//
// Discretisation: explicit Euler of the filter at the control period dt. At tick k:
//   v_k = q_c,k + B q_k,  tau_k from (e_k, v_k, eps_k),  q_c,k+1 = q_c,k - dt A Phi(v_k).
// Initial condition q_c,0 = 0 ("controller initial conditions zero", section 4), so
// v_0 = B q_0.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "controllers/controller.h"
#include "math/nonlinear.h"

namespace armbench {

// An element-wise shaping function of the paper.
struct Shape {
  enum Kind { kIdentity, kSig, kSat, kTanh };
  Kind kind = kIdentity;
  double a = 1.0;  // exponent of Sig^a / Sat^a (eq. (13)-(15)); unused otherwise
  double operator()(double x) const {
    switch (kind) {
      case kIdentity:
        return x;
      case kSig:
        return SigPow(x, a);  // eq. (13)
      case kSat:
        return SatPow(x, a);  // eq. (14)-(15)
      case kTanh:
        return std::tanh(x);  // eq. (42)-(44)
    }
    return x;
  }
};

struct OutputFeedbackPdLaw {
  Shape feedback;             // F
  Shape filter;               // Phi
  bool synchronized = false;  // include -(I + lambda T)^T Ke F(eps); needs n >= 2
  double lambda = 0.0;
  Eigen::VectorXd kp, kd, ke, A, B;  // diagonals of Kp, Kd, Ke, A, B; ke unused if !synchronized
};

class OutputFeedbackPd final : public Controller {
 public:
  // Throws InputError when the law is synchronized and the arm has fewer than 2 joints.
  OutputFeedbackPd(PluginSetup setup, OutputFeedbackPdLaw law);

  void Reset(const Eigen::VectorXd& q_meas0) override;
  UpdateStatus Update(const ControlInput& in, Eigen::Ref<Eigen::VectorXd> tau) override;
  // "v" always; "eps" if synchronized; "E" whenever n >= 2 (the paper plots the
  // synchronization error of the unsynchronized laws too, Fig. 5 and 9).
  std::vector<std::string> SignalNames() const override;
  const Eigen::VectorXd& Signal(int k) const override;
  // Eq. (22) when F is bounded by 1 (Sat^a1, Tanh): the saturated laws; none for LOPD+S.
  std::optional<Eigen::VectorXd> TorqueBound(const Eigen::VectorXd& kappa_g) const override;

  // Filter state q_c (the value the next Update starts from). SetFilterState overrides it,
  // e.g. to start from a non-zero controller state in tests.
  const Eigen::VectorXd& FilterState() const { return qc_; }
  void SetFilterState(const Eigen::VectorXd& qc);
  const OutputFeedbackPdLaw& law() const { return law_; }

 private:
  std::unique_ptr<NominalDynamics> nominal_;
  OutputFeedbackPdLaw law_;
  double dt_;
  Eigen::MatrixXd T_;              // eq. (11)
  Eigen::MatrixXd coupling_;       // I + lambda T, eq. (12)
  Eigen::MatrixXd coupling_t_ke_;  // (I + lambda T)^T Ke, eq. (16)
  Eigen::VectorXd qc_, v_, e_, E_, eps_, f_eps_, g_;
  std::vector<const Eigen::VectorXd*> signals_;
  std::vector<std::string> signal_names_;
};

// Parameter declarations shared by the five plugins; each plugin lists the ones it uses. The
// defaults are the paper's section 4 values for its 3-DOF arm.
namespace ofpd_params {
ParamSpec Kp();       // "kp", default [10, 6, 6]: a 3-DOF default, give it on other arms
ParamSpec Kd();       // "kd", default [14, 6, 6]: likewise
ParamSpec Ke();       // "ke", default 8
ParamSpec FilterA();  // "A", default 100
ParamSpec FilterB();  // "B", default 20
ParamSpec Lambda();   // "lambda", default 0.2
ParamSpec A1();       // "a1", default 0.5, in (0, 1)
ParamSpec A2();       // "a2", optional: absent -> (a1 + 1) / 2
ParamSpec Filter();   // "filter": "sig" (eq. 18) or "sat" (Remark 2, eq. 38)
}  // namespace ofpd_params

// Reads kp, kd, A, B (and ke, lambda when `synchronized`) into a law.
OutputFeedbackPdLaw GainsFromParams(const ParamValues& p, bool synchronized);
// a2 from the parameters: the given value, or (a1 + 1) / 2 (text under eq. (18)).
double FilterExponent(const ParamValues& p);
// Phi of the finite-time family: Sig^a2 (eq. 18) or Sat^a2 (eq. 38), by the "filter" string.
Shape FiniteTimeFilter(const ParamValues& p);

}  // namespace armbench
