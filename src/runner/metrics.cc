// SPDX-License-Identifier: MIT
#include "runner/metrics.h"

#include <algorithm>
#include <cmath>

namespace armbench {

using nlohmann::json;

namespace {

std::vector<double> Vec(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

Eigen::VectorXd Rms(const Eigen::VectorXd& sum_sq, long count) {
  if (count == 0) return sum_sq;  // zero: no row in the window
  return (sum_sq / static_cast<double>(count)).cwiseSqrt();
}

// First time after which |e| stays <= band for the rest of the run; null when it never does.
json SettlingTime(long last_out, double t_in, long rows) {
  return last_out == rows - 1 ? json(nullptr) : json(t_in);
}

}  // namespace

MetricsAccumulator::MetricsAccumulator(const PreparedRun& run)
    : run_(run),
      L_(run.record_layout),
      n_(run.record_layout.n),
      from_(std::min<long>(run.steps,
                           std::lround(run.scenario.metrics_from / run.scenario.timestep))),
      lag_(run.scenario.torque_lag),
      // metrics.exclude_after_torque_steps: the rows within `window` seconds after a friction
      // torque step, i.e. after a sign change of any joint's reference velocity (PD+
      // feedforward switches its Coulomb term with sgn of the reference velocity),
      // taken as the sign of the reference's step-to-step difference.
      exclude_width_(run.scenario.exclude_after_torque_steps > 0
                         ? std::max<long>(1, std::lround(run.scenario.exclude_after_torque_steps /
                                                         run.scenario.timestep))
                         : 0),
      setpoint_(run.reference->IsSetpoint()) {
  auto sums = [&] {
    ErrorSums s;
    s.max_abs.setZero(n_);
    s.sum_sq.setZero(n_);
    return s;
  };
  tracking_ = sums();
  tau_error_.assign(L_.observer_ids.size(), sums());
  qd_error_.assign(L_.observer_ids.size(), sums());
  diverged_at_.assign(L_.observer_ids.size(), std::nan(""));
  lag_ring_.setZero(static_cast<long>(lag_ + 1) * n_);
  prev_ref_.setZero(n_);
  last_ref_sign_.assign(n_, 0);
  peak_.setZero(n_);
  peak_cmd_.setZero(n_);
  above_.setZero(n_);
  e0_.setZero(n_);
  sign0_.setZero(n_);
  settle_band_.setZero(n_);
  overshoot_.setZero(n_);
  iae_.setZero(n_);
  final_error_.setZero(n_);
  last_out_settle_.assign(n_, -1);
  last_out_precise_.assign(n_, -1);
  t_in_settle_.assign(n_, 0.0);
  t_in_precise_.assign(n_, 0.0);
}

void MetricsAccumulator::AddError(ErrorSums& s, const double* x, const double* ref) {
  ++s.count;
  for (int j = 0; j < n_; ++j) {
    const double e = x[j] - ref[j];
    s.max_abs[j] = std::max(s.max_abs[j], std::fabs(e));
    s.sum_sq[j] += e * e;
  }
}

void MetricsAccumulator::Add(long k, const double* row) {
  rows_ = k + 1;
  const Scenario& s = run_.scenario;
  // The applied torque of row k, kept for scoring row k + lag.
  double* tau_k = lag_ring_.data() + (k % (lag_ + 1)) * n_;
  for (int j = 0; j < n_; ++j) tau_k[j] = row[L_.tau + j];
  if (exclude_width_ > 0 && k >= 1) {
    for (int j = 0; j < n_; ++j) {
      const double d = row[L_.ref + j] - prev_ref_[j];
      const int sign = (d > 0) - (d < 0);
      if (sign == 0) continue;
      if (last_ref_sign_[j] != 0 && sign != last_ref_sign_[j])
        skip_until_ = std::max(skip_until_, k + exclude_width_);
      last_ref_sign_[j] = sign;
    }
  }
  for (int j = 0; j < n_; ++j) prev_ref_[j] = row[L_.ref + j];

  // The runner writes NaN into a diverged observer's columns from the row it diverged on.
  for (size_t i = 0; i < L_.observer_ids.size(); ++i)
    if (std::isnan(diverged_at_[i]) && std::isnan(row[L_.tau_hat[i]])) diverged_at_[i] = row[L_.t];
  if (k >= from_) {
    AddError(tracking_, row + L_.q, row + L_.ref);
    const bool excluded = k < skip_until_;
    const bool scored = k >= lag_ && !excluded;
    const double* tau_lagged = lag_ring_.data() + (scored ? (k - lag_) % (lag_ + 1) : 0) * n_;
    for (size_t i = 0; i < L_.observer_ids.size(); ++i) {
      if (!std::isnan(diverged_at_[i])) continue;
      // tau_hat of row k has consumed q(t_k); the last torque that q(t_k) can reveal is the
      // one applied over [t_{k-1}, t_k], i.e. tau of row k - 1 (kObserverTorqueLag, the
      // default of metrics.torque_lag).
      if (scored) AddError(tau_error_[i], row + L_.tau_hat[i], tau_lagged);
      AddError(qd_error_[i], row + L_.qd_hat[i], row + L_.qd);
    }
  }
  for (int j = 0; j < n_; ++j) {
    const double tau = std::fabs(row[L_.tau + j]), cmd = std::fabs(row[L_.tau_cmd + j]);
    peak_[j] = std::max(peak_[j], tau);
    peak_cmd_[j] = std::max(peak_cmd_[j], cmd);
    if (cmd > run_.layout.tau_max[j]) above_[j] += 1;
  }
  if (!setpoint_) return;
  const double dt = s.timestep;
  for (int j = 0; j < n_; ++j) {
    const double e = row[L_.e + j];
    if (k == 0) {
      e0_[j] = e;
      sign0_[j] = e > 0 ? 1.0 : (e < 0 ? -1.0 : 0.0);
      settle_band_[j] = s.settle_tolerance * std::fabs(e);
    }
    // Settling: the time of the row after the last one outside the band.
    if (std::fabs(e) > settle_band_[j])
      last_out_settle_[j] = k;
    else if (last_out_settle_[j] == k - 1)
      t_in_settle_[j] = row[L_.t];
    if (std::fabs(e) > s.precision_band)
      last_out_precise_[j] = k;
    else if (last_out_precise_[j] == k - 1)
      t_in_precise_[j] = row[L_.t];
    overshoot_[j] = std::max(overshoot_[j], -sign0_[j] * e);  // error past zero, against its start
    iae_[j] += std::fabs(e) * dt;
    final_error_[j] = e;
  }
}

json MetricsAccumulator::Finish() const {
  const Scenario& s = run_.scenario;
  json m;
  m["name"] = s.metrics_name.empty() ? s.name : s.metrics_name;
  m["steps"] = rows_;
  m["metrics_from"] = s.metrics_from;
  if (s.torque_lag != kObserverTorqueLag) m["torque_lag"] = s.torque_lag;  // only when not default
  if (s.exclude_after_torque_steps > 0)
    m["exclude_after_torque_steps"] = s.exclude_after_torque_steps;
  m["tracking"] = {{"max_abs_error", Vec(tracking_.max_abs)},
                   {"rms_error", Vec(Rms(tracking_.sum_sq, tracking_.count))}};
  json limit = json::array(), exceeded = json::array();
  for (int j = 0; j < n_; ++j) {
    limit.push_back(std::isfinite(run_.layout.tau_max[j]) ? json(run_.layout.tau_max[j])
                                                          : json(nullptr));
    exceeded.push_back(above_[j] > 0);
  }
  m["torque"] = {{"peak_abs", Vec(peak_)},
                 {"peak_abs_cmd", Vec(peak_cmd_)},
                 {"tau_max", limit},
                 {"limit_mode", s.torque_limit},
                 {"cmd_exceeded_limit", exceeded},
                 {"fraction_cmd_above_limit", Vec(above_ / std::max<double>(1.0, rows_))}};
  json obs = json::object();
  for (size_t i = 0; i < L_.observer_ids.size(); ++i)
    if (!std::isnan(diverged_at_[i]))  // no figures: they would measure the blow-up
      obs[L_.observer_ids[i]] = {{"kind", s.observers[i].kind}, {"diverged_at_s", diverged_at_[i]}};
    else
      obs[L_.observer_ids[i]] = {
          {"kind", s.observers[i].kind},
          {"tau_error_max", Vec(tau_error_[i].max_abs)},
          {"tau_error_rms", Vec(Rms(tau_error_[i].sum_sq, tau_error_[i].count))},
          {"qd_error_max", Vec(qd_error_[i].max_abs)},
          {"qd_error_rms", Vec(Rms(qd_error_[i].sum_sq, qd_error_[i].count))}};
  m["observers"] = obs;
  if (!setpoint_) return m;

  json sp, settle = json::array(), precise = json::array();
  Eigen::VectorXd overshoot_pct = Eigen::VectorXd::Zero(n_);
  double t_min = INFINITY, t_max = -INFINITY;
  bool all_settled = true;
  for (int j = 0; j < n_; ++j) {
    json ts = SettlingTime(last_out_settle_[j], t_in_settle_[j], rows_);
    settle.push_back(ts);
    precise.push_back(SettlingTime(last_out_precise_[j], t_in_precise_[j], rows_));
    if (ts.is_null()) {
      all_settled = false;
    } else {
      t_min = std::min(t_min, ts.get<double>());
      t_max = std::max(t_max, ts.get<double>());
    }
    if (e0_[j] != 0) overshoot_pct[j] = 100.0 * overshoot_[j] / std::fabs(e0_[j]);
  }
  sp["initial_error"] = Vec(e0_);
  sp["settling_time"] = settle;
  sp["settling_spread"] = all_settled ? json(t_max - t_min) : json(nullptr);
  sp["settling_time_all"] = all_settled ? json(t_max) : json(nullptr);
  sp["precision_time"] = precise;
  sp["overshoot"] = Vec(overshoot_);
  sp["overshoot_percent"] = Vec(overshoot_pct);
  sp["iae"] = Vec(iae_);
  sp["final_error"] = Vec(final_error_);
  m["setpoint"] = sp;
  return m;
}

json ComputeMetrics(const PreparedRun& run, const Record& record) {
  MetricsAccumulator acc(run);
  for (long k = 0; k < record.rows; ++k) acc.Add(k, record.Row(k));
  return acc.Finish();
}

}  // namespace armbench
