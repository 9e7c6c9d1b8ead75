// SPDX-License-Identifier: MIT
// The per-run figures of metrics.json, accumulated row by row while the run steps (no full
// record needed: runner/row_stream.h), or from a kept record after the run (the same
// accumulator fed the record's rows, so both give identical numbers).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <vector>

#include "runner/record.h"
#include "runner/row_stream.h"
#include "runner/runner.h"

namespace armbench {

// Observer torque estimates are scored against the torque applied one physics step earlier:
// tau_hat in row k (after the observer consumed q(t_k)) against tau in row k - 1, the torque
// applied over [t_{k-1}, t_k] and so the last one the measured angle can reveal. Velocity
// estimates are scored against the true velocity of the same row.
inline constexpr int kObserverTorqueLag = 1;

// Tracking error, torque peaks and limit use, each observer's torque/velocity error over the
// metrics window, and for setpoint runs the regulation figures (settling, overshoot, IAE,
// final error). A study adds its own figures (e.g. the controller study's synchronization
// error) through a post-run hook. Layout documented in docs/outputs.md.
//
// Memory is fixed at construction: running max and sum of squares per joint, a ring of the
// last torque_lag + 1 applied torques for the scoring lag, the end of the current
// exclude_after_torque_steps window (the window lies after a sign change, so it is known when
// the change is seen), and per joint the last row outside each settling band.
class MetricsAccumulator final : public RowAccumulator {
 public:
  // `run` must outlive the accumulator (its scenario is read again by Finish).
  explicit MetricsAccumulator(const PreparedRun& run);
  void Add(long k, const double* row) override;
  // The figures over the rows added so far (all of the run's).
  nlohmann::json Finish() const;

 private:
  // max |x| and sum of squares of one column block against another, over the window.
  struct ErrorSums {
    Eigen::VectorXd max_abs, sum_sq;
    long count = 0;
  };
  void AddError(ErrorSums& s, const double* x, const double* ref);

  const PreparedRun& run_;
  const RecordLayout& L_;
  const int n_;
  const long from_;           // first row of the metrics window
  const int lag_;             // metrics.torque_lag
  const long exclude_width_;  // rows after a torque step left out; 0 = off
  long rows_ = 0;
  ErrorSums tracking_;
  std::vector<ErrorSums> tau_error_, qd_error_;  // per observer
  std::vector<double> diverged_at_;              // per observer: t of its first NaN row, or NaN
  Eigen::VectorXd lag_ring_;                     // (lag + 1) x n applied torques
  Eigen::VectorXd prev_ref_;
  std::vector<int> last_ref_sign_;
  long skip_until_ = 0;  // rows below it are inside an exclusion window
  Eigen::VectorXd peak_, peak_cmd_, above_;
  // Setpoint runs.
  const bool setpoint_;
  Eigen::VectorXd e0_, sign0_, settle_band_, overshoot_, iae_, final_error_;
  std::vector<long> last_out_settle_, last_out_precise_;  // last row outside the band
  std::vector<double> t_in_settle_, t_in_precise_;        // t of the row after it
};

// The figures of a kept record (its rows fed through a MetricsAccumulator).
nlohmann::json ComputeMetrics(const PreparedRun& run, const Record& record);

}  // namespace armbench
