// SPDX-License-Identifier: MIT
// `my_pd`: a joint-space PD with model gravity compensation, written against the C++ layer of
// armbench/plugin.hpp (the whole plugin is this file):
//   tau = G(q) + Kp (q_ref - q) + Kd (qd_ref - v)
// where q is the measured angle and v its first-order low-passed finite difference,
//   v_k = a v_{k-1} + (1 - a) (q_k - q_{k-1}) / dt,   a = exp(-2 pi f_c dt),
// since a controller sees the encoder only, never the true velocity.
#include <armbench/plugin.hpp>
#include <cmath>
#include <stdexcept>
#include <vector>

class MyPd {
 public:
  static constexpr const char* kKind = "my_pd";
  static constexpr const char* kSummary = "PD + gravity compensation (example C++ plugin)";
  static std::vector<armbench::sdk::Param> Params() {
    using armbench::sdk::Number;
    using armbench::sdk::Vector;
    return {Vector("kp", 400, ARMBENCH_RULE_POSITIVE, "proportional gain [N m/rad]"),
            Vector("kd", 40, ARMBENCH_RULE_NON_NEGATIVE, "derivative gain [N m s/rad]"),
            Number("velocity_cutoff_hz", 50, ARMBENCH_RULE_POSITIVE,
                   "cutoff of the velocity estimate's low-pass filter [Hz]")};
  }

  explicit MyPd(const armbench::sdk::Setup& s)
      : n_(s.n()),
        dt_(s.dt()),
        kp_(s.Vector("kp")),
        kd_(s.Vector("kd")),
        a_(std::exp(-2 * M_PI * s.Number("velocity_cutoff_hz") * s.dt())),
        dynamics_(s.dynamics()),
        q_prev_(n_),
        v_(n_),
        g_(n_) {
    if (s.Number("velocity_cutoff_hz") * s.dt() >= 0.5)
      throw std::invalid_argument("velocity_cutoff_hz must be below the Nyquist rate 1/(2 dt)");
  }

  void Reset(const double* q0) {
    for (int i = 0; i < n_; ++i) q_prev_[i] = q0[i], v_[i] = 0;
  }

  const char* Update(const armbench_control_input& in, double* tau) {
    dynamics_.Gravity(in.q_meas, g_.data());
    for (int i = 0; i < n_; ++i) {
      v_[i] = a_ * v_[i] + (1 - a_) * (in.q_meas[i] - q_prev_[i]) / dt_;
      q_prev_[i] = in.q_meas[i];
      tau[i] = g_[i] + kp_[i] * (in.q_ref[i] - in.q_meas[i]) + kd_[i] * (in.qd_ref[i] - v_[i]);
    }
    return nullptr;
  }

 private:
  int n_;
  double dt_;
  std::vector<double> kp_, kd_;
  double a_;
  armbench::sdk::Dynamics dynamics_;
  std::vector<double> q_prev_, v_, g_;  // sized once: Update allocates nothing
};

ARMBENCH_PLUGIN("my_pd 1.0", armbench::sdk::Observers<>, armbench::sdk::Controllers<MyPd>)
