// SPDX-License-Identifier: MIT
// The observer study's excitation trajectory sized to the arm (references/excitation_terms.h):
// the same finite Fourier series as `sinusoid`, its terms computed at load from each joint's
// range and a speed limit, so one scenario fits an arm of any joint count and ranges.
#include <cstdio>

#include "core/error.h"
#include "references/excitation_terms.h"
#include "references/sinusoid.h"

namespace armbench {
namespace {

std::vector<ParamSpec> ExcitationParams() {
  return {
      {"range_fraction", ParamKind::kVector, 0.25, ParamRule::kUnitInterval,
       "largest excursion from the centre of each joint's range, as a fraction of its half-range "
       "(an unlimited joint's half-range is pi); the terms' amplitudes sum to it"},
      {"speed_limit", ParamKind::kNumber, 1.0, ParamRule::kPositive,
       "peak joint speed [rad/s]: a joint's amplitudes are scaled down until sum 2 pi f a <= it"},
      {"base_frequency_hz", ParamKind::kNumber, 0.1, ParamRule::kPositive,
       "frequency of the first of the 4 terms [Hz]; the others at 2, 3, 4 x it"},
  };
}

std::unique_ptr<Reference> MakeExcitation(const ReferenceSetup& setup, const ParamValues& p) {
  const double base = p.Number("base_frequency_hz");
  const double nyquist = 0.5 / setup.control_period;
  if (!(kExcitationTerms * base < nyquist)) {
    char buf[240];
    std::snprintf(buf, sizeof(buf),
                  "reference.base_frequency_hz: expected %d x it below half the control rate (< "
                  "%.6g Hz at a control period of %.6g s), got %.6g",
                  kExcitationTerms, nyquist, setup.control_period, base);
    throw InputError(buf);
  }
  const Eigen::VectorXd& fraction = p.Vector("range_fraction");
  const int n = setup.n;
  Eigen::MatrixXd amp(n, kExcitationTerms), freq(n, kExcitationTerms), phase(n, kExcitationTerms);
  for (int j = 0; j < n; ++j) {
    const ExcitationTerms e =
        ExcitationFor(j, setup.arm.half_range[j], fraction[j], p.Number("speed_limit"), base);
    for (int k = 0; k < kExcitationTerms; ++k) {
      amp(j, k) = e.amplitude[k];
      freq(j, k) = e.frequency_hz[k];
      phase(j, k) = e.phase[k];
    }
  }
  return MakeSinusoid(setup.arm.centre, amp, freq, phase);
}

}  // namespace

const ReferenceInfo& ExcitationInfo() {
  static const ReferenceInfo info{
      "excitation",
      "the observer study's 4-term Fourier excitation sized to each joint's range and a speed "
      "limit",
      &ExcitationParams, &MakeExcitation};
  return info;
}

}  // namespace armbench
