// SPDX-License-Identifier: MIT
// The observer study's excitation sized to one joint: a 4-term Fourier series at base x (1, 2,
// 3, 4) Hz (scenarios/er3_table2.json uses 0.1-0.4 Hz), amplitudes halving term to term and
// together `fraction` of the joint's half-range (their sum bounds the excursion from the
// centre), scaled down until the peak speed sum_k 2 pi f_k a_k is at most speed_limit. Phases
// rotate through er3_table2.json's first row joint to joint, so the joints do not move in step.
#pragma once

namespace armbench {

constexpr int kExcitationTerms = 4;

struct ExcitationTerms {
  double amplitude[kExcitationTerms];  // [rad]
  double frequency_hz[kExcitationTerms];
  double phase[kExcitationTerms];  // [rad]
};

// joint: 0-based index (chooses the phase rotation). speed_limit > 0 [rad/s], base_hz > 0.
ExcitationTerms ExcitationFor(int joint, double half_range, double fraction, double speed_limit,
                              double base_hz);

}  // namespace armbench
