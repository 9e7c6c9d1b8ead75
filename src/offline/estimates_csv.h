// SPDX-License-Identifier: MIT
// An estimate computed outside armbench (MATLAB, Simulink, Python, a hardware log) for one run:
// the CSV `armbench score --estimates` reads. One header row, then one row per row of the run's
// exported inputs (armbench export), columns
//   t, tau_hat1..n            required: time [s], torque estimate [N m] after the tick at t
//   qd_hat1..n                optional, all or none: velocity estimate [rad/s]
// in any order. Every cell a finite number; t must be the run's time base, t_k = k h, to within
// h / 1000 (a file of another run, another timestep or another duration is refused).
#pragma once

#include <string>
#include <vector>

namespace armbench {

struct EstimatesTimeBase {
  long rows = 0;        // the run's rows (one per physics step)
  double timestep = 0;  // h [s]
  int joints = 0;       // n
};

struct ExternalEstimates {
  int joints = 0;
  long rows = 0;
  std::vector<double> tau_hat;  // rows x joints, row-major
  std::vector<double> qd_hat;   // rows x joints, or empty when the file has no qd_hat columns
  bool has_qd_hat() const { return !qd_hat.empty(); }
};

// The columns an estimates file of an n-joint run has, as the messages and the help name them.
std::string EstimatesColumnsText(int joints);

// Reads and checks `path` against the run. Throws InputError with one line naming the file, the
// line or column, and what was expected.
ExternalEstimates ReadEstimatesCsv(const std::string& path, const EstimatesTimeBase& run);

}  // namespace armbench
