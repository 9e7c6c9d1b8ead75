// SPDX-License-Identifier: MIT
#include "references/excitation_terms.h"

namespace armbench {

ExcitationTerms ExcitationFor(int joint, double half_range, double fraction, double speed_limit,
                              double base_hz) {
  constexpr double kPi = 3.14159265358979323846;
  constexpr double kWeights[kExcitationTerms] = {8, 4, 2, 1};  // sum 15
  constexpr double kPhases[kExcitationTerms] = {0.0, 1.0, 2.0, 0.5};
  ExcitationTerms t{};
  double speed = 0;
  for (int k = 0; k < kExcitationTerms; ++k) {
    t.amplitude[k] = fraction * half_range * kWeights[k] / 15.0;
    t.frequency_hz[k] = base_hz * (k + 1);
    t.phase[k] = kPhases[(k + joint) % kExcitationTerms];
    speed += 2 * kPi * t.frequency_hz[k] * t.amplitude[k];
  }
  if (speed > speed_limit)
    for (double& a : t.amplitude) a *= speed_limit / speed;
  return t;
}

}  // namespace armbench
