// SPDX-License-Identifier: MIT
// The joint-angle sensor: q_meas_i = quantise_i(q_i + n_i), n_i ~ N(0, noise_std_i^2) per
// joint i and sample, quantise_i(x) = resolution_i * round(x / resolution_i) (an incremental
// encoder's count; resolution_i = 0: none). While any joint is noisy, every joint draws its
// deviate each sample (a noise-free joint adds nothing), so the deviates of joint i do not
// depend on the other joints' noise levels: a per-joint calibration compares runs on common
// random numbers. With one level for every joint this is the scalar sensor, draw for draw.
// Randomness comes only from this object's own generator, seeded by the scenario's seed: the
// same seed gives the same noise on any machine thread count. The normal deviates are made
// here (Marsaglia's polar method over std::mt19937_64, both fully specified) rather than with
// std::normal_distribution, whose algorithm differs between standard libraries.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace armbench {

class EncoderModel {
 public:
  // noise_std and resolution: one entry per joint.
  EncoderModel(const Eigen::VectorXd& noise_std, const Eigen::VectorXd& resolution,
               std::uint64_t seed);
  // The same level for each of n joints.
  EncoderModel(double noise_std, double resolution, int n, std::uint64_t seed)
      : EncoderModel(Eigen::VectorXd::Constant(n, noise_std),
                     Eigen::VectorXd::Constant(n, resolution), seed) {}
  // q_meas = quantise(q + noise). No allocation.
  void Measure(const double* q_true, Eigen::Ref<Eigen::VectorXd> q_meas);
  // One standard normal deviate (exposed for tests).
  double StandardNormal();

 private:
  Eigen::VectorXd noise_std_, resolution_;
  bool noisy_;  // any joint has noise
  std::mt19937_64 rng_;
  bool has_spare_ = false;
  double spare_ = 0;
};

}  // namespace armbench
