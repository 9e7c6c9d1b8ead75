// SPDX-License-Identifier: MIT
#include "runner/encoder_model.h"

#include <cmath>

#include "core/error.h"

namespace armbench {

EncoderModel::EncoderModel(const Eigen::VectorXd& noise_std, const Eigen::VectorXd& resolution,
                           std::uint64_t seed)
    : noise_std_(noise_std),
      resolution_(resolution),
      noisy_((noise_std.array() > 0).any()),
      rng_(seed) {
  ARMBENCH_DEMAND(noise_std.size() == resolution.size());
}

double EncoderModel::StandardNormal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Uniform in (-1, 1) from the top 53 bits of one 64-bit draw.
  auto uniform = [this] { return (static_cast<double>(rng_() >> 11) * 0x1.0p-53) * 2.0 - 1.0; };
  double u, v, s;
  do {
    u = uniform();
    v = uniform();
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * f;
  has_spare_ = true;
  return u * f;
}

void EncoderModel::Measure(const double* q_true, Eigen::Ref<Eigen::VectorXd> q_meas) {
  ARMBENCH_DEMAND(q_meas.size() == noise_std_.size());
  for (Eigen::Index i = 0; i < q_meas.size(); ++i) {
    double x = q_true[i];
    if (noisy_) {
      const double n = StandardNormal();
      if (noise_std_[i] > 0) x += noise_std_[i] * n;
    }
    if (resolution_[i] > 0) x = resolution_[i] * std::round(x / resolution_[i]);
    q_meas[i] = x;
  }
}

}  // namespace armbench
