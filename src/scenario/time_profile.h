// SPDX-License-Identifier: MIT
// The time course of a scheduled disturbance (disturbances[].shape): u = t - start,
//   step      a                       for u >= 0 (until start + duration when duration > 0)
//   ramp      a min(1, u / duration)  for u >= 0 (rises over `duration`, then holds)
//   pulse     a                       for 0 <= u < duration
//   half_sine a sin(pi u / duration)  for 0 <= u < duration (an impact of width `duration`)
//   sinusoid  a sin(2 pi f u)         for u >= 0 (until start + duration when duration > 0)
// and 0 before the onset. Evaluated in the step loop: no allocation.
#pragma once

#include <cmath>

namespace armbench {

enum class PulseShape { kStep, kRamp, kPulse, kHalfSine, kSinusoid };

struct TimeProfile {
  PulseShape shape = PulseShape::kStep;
  double start = 0, duration = 0, amplitude = 0, frequency = 1;

  double At(double t) const {
    const double u = t - start;
    if (u < 0) return 0;
    switch (shape) {
      case PulseShape::kStep:
        return duration > 0 && u >= duration ? 0 : amplitude;
      case PulseShape::kRamp:
        return u >= duration ? amplitude : amplitude * u / duration;
      case PulseShape::kPulse:
        return u < duration ? amplitude : 0;
      case PulseShape::kHalfSine:
        return u < duration ? amplitude * std::sin(M_PI * u / duration) : 0;
      case PulseShape::kSinusoid:
        return duration > 0 && u >= duration ? 0 : amplitude * std::sin(2 * M_PI * frequency * u);
    }
    return 0;
  }
  // End of the event's window: where the torque returns to zero, or the run's end when it holds.
  double End(double run_end) const {
    const bool holds =
        shape == PulseShape::kRamp ||
        ((shape == PulseShape::kStep || shape == PulseShape::kSinusoid) && duration == 0);
    return holds ? run_end : std::fmin(run_end, start + duration);
  }
};

}  // namespace armbench
