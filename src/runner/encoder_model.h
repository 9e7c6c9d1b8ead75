// The joint-angle sensor: q_meas = quantise(q + n), n ~ N(0, noise_std^2) per joint and
// sample, quantise(x) = resolution * round(x / resolution) (an incremental encoder's count).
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
  EncoderModel(double noise_std, double resolution, std::uint64_t seed);
  // q_meas = quantise(q + noise). No allocation.
  void Measure(const double* q_true, Eigen::Ref<Eigen::VectorXd> q_meas);
  // One standard normal deviate (exposed for tests).
  double StandardNormal();

 private:
  double noise_std_, resolution_;
  std::mt19937_64 rng_;
  bool has_spare_ = false;
  double spare_ = 0;
};

}  // namespace armbench
