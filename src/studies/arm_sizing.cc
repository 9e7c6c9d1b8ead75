// SPDX-License-Identifier: MIT
#include "studies/arm_sizing.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "references/excitation_terms.h"

namespace armbench {
namespace {

double Round(double v) { return std::round(v * 1e4) / 1e4; }

}  // namespace

nlohmann::json GainsFromLimits(const Eigen::VectorXd& tau_max, double per_n_m, double fallback) {
  nlohmann::json out;
  for (int j = 0; j < tau_max.size(); ++j) {
    const double g = std::isfinite(tau_max[j]) ? per_n_m * tau_max[j] : fallback;
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.3g", g);
    out.push_back(std::stod(buf));
  }
  return out;
}

nlohmann::json ExcitationReference(const ArmEnvelope& env, double speed_limit) {
  const int n = static_cast<int>(env.centre.size());
  nlohmann::json amplitude, frequency, phase, offset;
  for (int j = 0; j < n; ++j) {
    const ExcitationTerms e = ExcitationFor(j, env.half_range[j], kInitExcursion, speed_limit, 0.1);
    nlohmann::json ra, rf, rp;
    for (int k = 0; k < kExcitationTerms; ++k) {
      ra.push_back(std::floor(e.amplitude[k] * 1e4) / 1e4);  // down: the speed limit holds
      rf.push_back(Round(e.frequency_hz[k]));
      rp.push_back(e.phase[k]);
    }
    amplitude.push_back(ra);
    frequency.push_back(rf);
    phase.push_back(rp);
    offset.push_back(Round(env.centre[j]));
  }
  return {{"kind", "sinusoid"},
          {"offset", offset},
          {"amplitude", amplitude},
          {"frequency_hz", frequency},
          {"phase", phase}};
}

nlohmann::json SetpointReference(const ArmEnvelope& env) {
  nlohmann::json q;
  for (int j = 0; j < env.centre.size(); ++j)
    q.push_back(
        Round(env.centre[j] + (j % 2 ? -kInitExcursion : kInitExcursion) * env.half_range[j]));
  return {{"kind", "setpoint"}, {"q", q}};
}

}  // namespace armbench
