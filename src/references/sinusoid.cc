// SPDX-License-Identifier: MIT
// A finite Fourier series per joint, the excitation trajectory of dynamic identification:
//   q_i(t) = offset_i + sum_k amplitude_ik sin(2 pi frequency_ik t + phase_ik),
// with exact first and second derivatives.
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "references/sinusoid.h"

namespace armbench {
namespace {

class Sinusoid final : public Reference {
 public:
  Sinusoid(Eigen::VectorXd offset, Eigen::MatrixXd amp, Eigen::MatrixXd freq, Eigen::MatrixXd phase)
      : offset_(std::move(offset)),
        amp_(std::move(amp)),
        w_(2 * M_PI * freq),
        phase_(std::move(phase)),
        amp_w_(amp_.cwiseProduct(w_)),
        amp_w2_(amp_w_.cwiseProduct(w_)) {}

  void Evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                Eigen::Ref<Eigen::VectorXd> qdd) const override {
    for (Eigen::Index i = 0; i < offset_.size(); ++i) {
      double p = offset_[i], v = 0, a = 0;
      for (Eigen::Index k = 0; k < amp_.cols(); ++k) {
        const double arg = w_(i, k) * t + phase_(i, k);
        const double s = std::sin(arg), c = std::cos(arg);
        p += amp_(i, k) * s;
        v += amp_w_(i, k) * c;
        a -= amp_w2_(i, k) * s;
      }
      q[i] = p;
      qd[i] = v;
      qdd[i] = a;
    }
  }

 private:
  Eigen::VectorXd offset_;
  Eigen::MatrixXd amp_, w_, phase_;
  // amp w and (amp w) w, the products the derivatives evaluated left to right at every tick
  // (amp * w * c == (amp * w) * c in IEEE arithmetic: the same numbers, computed once).
  Eigen::MatrixXd amp_w_, amp_w2_;
};

std::vector<ParamSpec> SinusoidParams() {
  return {
      {"offset", ParamKind::kVector, 0.0, ParamRule::kAny, "per-joint offset [rad]"},
      {"amplitude", ParamKind::kTable, nullptr, ParamRule::kAny,
       "per-joint rows of sine amplitudes [rad] (required)"},
      {"frequency_hz", ParamKind::kTable, nullptr, ParamRule::kNonNegative,
       "per-joint rows of frequencies [Hz], same shape as amplitude (required)"},
      {"phase", ParamKind::kTable, nullptr, ParamRule::kAny,
       "per-joint rows of phases [rad], same shape as amplitude (required)"},
  };
}

// A frequency at or above half the control rate is not a trajectory the controller can follow:
// sampled once per period it is indistinguishable from a slower one (aliasing), and its
// derivatives (amplitude x (2 pi f)^2) overflow long before f reaches the largest double.
std::unique_ptr<Reference> MakeSinusoidFromParams(const ReferenceSetup& setup,
                                                  const ParamValues& p) {
  const double control_period = setup.control_period;
  const auto& a = p.Table("amplitude");
  const auto& f = p.Table("frequency_hz");
  const auto& ph = p.Table("phase");
  if (f.cols() != a.cols() || ph.cols() != a.cols())
    throw InputError(
        "reference: amplitude, frequency_hz and phase must have the same number of "
        "terms per joint (" +
        std::to_string(a.cols()) + ", " + std::to_string(f.cols()) + ", " +
        std::to_string(ph.cols()) + ")");
  const double nyquist = 0.5 / control_period;
  for (Eigen::Index i = 0; i < f.rows(); ++i)
    for (Eigen::Index k = 0; k < f.cols(); ++k)
      if (!(f(i, k) < nyquist)) {
        char buf[240];
        std::snprintf(buf, sizeof(buf),
                      "reference.frequency_hz[%ld][%ld]: expected a frequency below half the "
                      "control rate (< %.6g Hz at a control period of %.6g s), got %.6g",
                      static_cast<long>(i), static_cast<long>(k), nyquist, control_period, f(i, k));
        throw InputError(buf);
      }
  return MakeSinusoid(p.Vector("offset"), a, f, ph);
}

}  // namespace

std::unique_ptr<Reference> MakeSinusoid(Eigen::VectorXd offset, Eigen::MatrixXd amplitude,
                                        Eigen::MatrixXd frequency_hz, Eigen::MatrixXd phase) {
  return std::make_unique<Sinusoid>(std::move(offset), std::move(amplitude),
                                    std::move(frequency_hz), std::move(phase));
}

const ReferenceInfo& SinusoidInfo() {
  static const ReferenceInfo info{
      "sinusoid", "sum of sinusoids per joint (finite Fourier series excitation trajectory)",
      &SinusoidParams, &MakeSinusoidFromParams};
  return info;
}

}  // namespace armbench
