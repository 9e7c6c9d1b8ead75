// SPDX-License-Identifier: MIT
// The full-rate record of a run: one row per physics step, preallocated before the run so the
// step loop only writes doubles. timeseries.csv is this table, every log.every-th row.
// Column order (joints numbered from 1) is the output contract documented in docs/outputs.md:
//   t, q1..n, qd1..n, q_meas1..n, tau1..n, ref1..n,
//   then per observer X: X.tau_hat1..n, X.qd_hat1..n,
//   then tau_cmd1..n, e1..n (e = q - ref), then controller signals ctrl.<name>1..n,
//   then, only in a run with disturbances: tau_ext1..n (ground truth), contact (1 when a
//   contact was active in the step), per observer X.tau_ext_hat1..n.
#pragma once

#include <string>
#include <vector>

namespace armbench {

struct RecordLayout {
  int n = 0;
  int t = 0, q = 0, qd = 0, q_meas = 0, tau = 0, ref = 0, tau_cmd = 0, e = 0;
  std::vector<std::string> observer_ids;
  std::vector<int> tau_hat, qd_hat;       // per observer: first column
  std::vector<std::string> signal_names;  // controller signals
  std::vector<int> signal;                // per signal: first column
  int tau_ext = -1, contact = -1;         // -1 without disturbances
  std::vector<int> tau_ext_hat;           // per observer; empty without disturbances
  int cols = 0;
  std::vector<std::string> names;  // all column names, in order

  static RecordLayout Make(int n, const std::vector<std::string>& observer_ids,
                           const std::vector<std::string>& signal_names,
                           bool external_torque = false);
};

struct Record {
  RecordLayout layout;
  long rows = 0;
  std::vector<double> data;  // rows x layout.cols, row-major

  double* Row(long k) { return data.data() + k * layout.cols; }
  const double* Row(long k) const { return data.data() + k * layout.cols; }
  double At(long k, int col) const { return data[k * layout.cols + col]; }
};

}  // namespace armbench
