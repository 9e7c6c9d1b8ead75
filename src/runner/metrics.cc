#include "runner/metrics.h"

#include <algorithm>
#include <cmath>

namespace armbench {
namespace {

using nlohmann::json;

std::vector<double> Vec(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

// max |x| and RMS of column block [col, col+n) of row k minus [ref, ref+n) of row k - lag, over
// rows [from, rows), leaving out the rows where `skip` (when given) is set.
void ErrorStats(const Record& r, int col, int ref, long from, Eigen::VectorXd& max_abs,
                Eigen::VectorXd& rms, int lag = 0, const std::vector<char>* skip = nullptr) {
  const int n = r.layout.n;
  max_abs.setZero(n);
  rms.setZero(n);
  long count = 0;
  for (long k = std::max<long>(from, lag); k < r.rows; ++k) {
    if (skip && (*skip)[k]) continue;
    ++count;
    for (int j = 0; j < n; ++j) {
      const double e = r.At(k, col + j) - r.At(k - lag, ref + j);
      max_abs[j] = std::max(max_abs[j], std::fabs(e));
      rms[j] += e * e;
    }
  }
  if (count > 0) rms = (rms / static_cast<double>(count)).cwiseSqrt();
}

// metrics.exclude_after_torque_steps: the rows within `window` seconds after a friction torque
// step, i.e. after a sign change of any joint's reference velocity (PD+ feedforward switches
// its Coulomb term with sgn of the reference velocity, issue 8), taken as the sign of the
// reference's step-to-step difference. Empty when window is 0 (off).
std::vector<char> RowsAfterTorqueSteps(const Record& r, double window, double timestep) {
  if (!(window > 0)) return {};
  std::vector<char> skip(r.rows, 0);
  const long width = std::max<long>(1, std::lround(window / timestep));
  for (int j = 0; j < r.layout.n; ++j) {
    int last_sign = 0;
    for (long k = 1; k < r.rows; ++k) {
      const double d = r.At(k, r.layout.ref + j) - r.At(k - 1, r.layout.ref + j);
      const int sign = (d > 0) - (d < 0);
      if (sign == 0) continue;
      if (last_sign != 0 && sign != last_sign)
        for (long m = k; m < std::min(r.rows, k + width); ++m) skip[m] = 1;
      last_sign = sign;
    }
  }
  return skip;
}

// First time after which |e| stays <= band for the rest of the run; null when it never does.
json SettlingTime(const Record& r, int col, double band) {
  long last_out = -1;
  for (long k = 0; k < r.rows; ++k)
    if (std::fabs(r.At(k, col)) > band) last_out = k;
  if (last_out == r.rows - 1) return nullptr;
  return last_out < 0 ? r.At(0, r.layout.t) : r.At(last_out + 1, r.layout.t);
}

json SetpointMetrics(const PreparedRun& run, const Record& r) {
  const int n = r.layout.n;
  const double dt = run.scenario.timestep;
  json m;
  json settle = json::array(), precise = json::array();
  Eigen::VectorXd overshoot = Eigen::VectorXd::Zero(n), overshoot_pct = Eigen::VectorXd::Zero(n),
                  iae = Eigen::VectorXd::Zero(n), final_err(n), e0(n);
  double t_min = INFINITY, t_max = -INFINITY;
  bool all_settled = true;
  for (int j = 0; j < n; ++j) {
    e0[j] = r.At(0, r.layout.e + j);
    json ts = SettlingTime(r, r.layout.e + j, run.scenario.settle_tolerance * std::fabs(e0[j]));
    settle.push_back(ts);
    precise.push_back(SettlingTime(r, r.layout.e + j, run.scenario.precision_band));
    if (ts.is_null()) {
      all_settled = false;
    } else {
      t_min = std::min(t_min, ts.get<double>());
      t_max = std::max(t_max, ts.get<double>());
    }
    const double sign0 = e0[j] > 0 ? 1.0 : (e0[j] < 0 ? -1.0 : 0.0);
    for (long k = 0; k < r.rows; ++k) {
      const double e = r.At(k, r.layout.e + j);
      overshoot[j] = std::max(overshoot[j], -sign0 * e);  // error past zero, against its start
      iae[j] += std::fabs(e) * dt;
    }
    if (e0[j] != 0) overshoot_pct[j] = 100.0 * overshoot[j] / std::fabs(e0[j]);
    final_err[j] = r.At(r.rows - 1, r.layout.e + j);
  }
  m["initial_error"] = Vec(e0);
  m["settling_time"] = settle;
  m["settling_spread"] = all_settled ? json(t_max - t_min) : json(nullptr);
  m["settling_time_all"] = all_settled ? json(t_max) : json(nullptr);
  m["precision_time"] = precise;
  m["overshoot"] = Vec(overshoot);
  m["overshoot_percent"] = Vec(overshoot_pct);
  m["iae"] = Vec(iae);
  m["final_error"] = Vec(final_err);
  return m;
}

}  // namespace

json ComputeMetrics(const PreparedRun& run, const Record& r) {
  const Scenario& s = run.scenario;
  const int n = r.layout.n;
  long from = std::min<long>(r.rows, std::lround(s.metrics_from / s.timestep));
  json m;
  m["name"] = s.metrics_name.empty() ? s.name : s.metrics_name;
  m["steps"] = r.rows;
  m["metrics_from"] = s.metrics_from;
  if (s.torque_lag != kObserverTorqueLag) m["torque_lag"] = s.torque_lag;  // only when not default
  if (s.exclude_after_torque_steps > 0)
    m["exclude_after_torque_steps"] = s.exclude_after_torque_steps;
  Eigen::VectorXd mx, rms;
  ErrorStats(r, r.layout.q, r.layout.ref, from, mx, rms);
  m["tracking"] = {{"max_abs_error", Vec(mx)}, {"rms_error", Vec(rms)}};

  Eigen::VectorXd peak = Eigen::VectorXd::Zero(n), peak_cmd = Eigen::VectorXd::Zero(n),
                  above = Eigen::VectorXd::Zero(n);
  for (long k = 0; k < r.rows; ++k) {
    for (int j = 0; j < n; ++j) {
      const double tau = std::fabs(r.At(k, r.layout.tau + j)),
                   cmd = std::fabs(r.At(k, r.layout.tau_cmd + j));
      peak[j] = std::max(peak[j], tau);
      peak_cmd[j] = std::max(peak_cmd[j], cmd);
      if (cmd > run.layout.tau_max[j]) above[j] += 1;
    }
  }
  json limit = json::array(), exceeded = json::array();
  for (int j = 0; j < n; ++j) {
    limit.push_back(std::isfinite(run.layout.tau_max[j]) ? json(run.layout.tau_max[j])
                                                         : json(nullptr));
    exceeded.push_back(above[j] > 0);
  }
  m["torque"] = {{"peak_abs", Vec(peak)},
                 {"peak_abs_cmd", Vec(peak_cmd)},
                 {"tau_max", limit},
                 {"limit_mode", s.torque_limit},
                 {"cmd_exceeded_limit", exceeded},
                 {"fraction_cmd_above_limit", Vec(above / std::max<double>(1.0, r.rows))}};

  json obs = json::object();
  const std::vector<char> skip = RowsAfterTorqueSteps(r, s.exclude_after_torque_steps, s.timestep);
  for (size_t i = 0; i < r.layout.observer_ids.size(); ++i) {
    Eigen::VectorXd tmax, trms, vmax, vrms;
    // tau_hat of row k has consumed q(t_k); the last torque that q(t_k) can reveal is the one
    // applied over [t_{k-1}, t_k], i.e. tau of row k - 1 (kObserverTorqueLag, the default of
    // metrics.torque_lag).
    ErrorStats(r, r.layout.tau_hat[i], r.layout.tau, from, tmax, trms, s.torque_lag,
               skip.empty() ? nullptr : &skip);
    ErrorStats(r, r.layout.qd_hat[i], r.layout.qd, from, vmax, vrms);
    obs[r.layout.observer_ids[i]] = {{"kind", s.observers[i].kind},
                                     {"tau_error_max", Vec(tmax)},
                                     {"tau_error_rms", Vec(trms)},
                                     {"qd_error_max", Vec(vmax)},
                                     {"qd_error_rms", Vec(vrms)}};
  }
  m["observers"] = obs;
  if (run.reference->IsSetpoint()) m["setpoint"] = SetpointMetrics(run, r);
  return m;
}

}  // namespace armbench
