#include "studies/collision/collision_metrics.h"

#include <algorithm>
#include <cmath>

namespace armbench {
namespace {

using json = nlohmann::json;

json Num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json Vec(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(Num(x));
  return a;
}

struct Event {
  double onset, end;
  int joint;  // -1: from the ground truth
  std::string source;
};

// Scheduled windows, then contact stretches (row k has contact in column `contact`).
std::vector<Event> Events(const RunView& run, const Record& r) {
  std::vector<Event> ev;
  for (const EventWindow& w : run.disturbances.windows())
    ev.push_back({w.onset, w.end, w.joint, w.source});
  const double h = run.scenario.timestep;
  const long merge = std::lround(0.1 / h);  // rebounds within 100 ms: the same collision
  long start = -1, last = -1;
  int count = 0;
  for (long k = 0; k <= r.rows; ++k) {
    const bool on = k < r.rows && r.At(k, r.layout.contact) > 0.5;
    if (on && start >= 0 && k - last > merge) {
      ev.push_back({start * h, (last + 1) * h, -1, "contact." + std::to_string(++count)});
      start = -1;
    }
    if (on) {
      if (start < 0) start = k;
      last = k;
    }
    if (k == r.rows && start >= 0)
      ev.push_back({start * h, (last + 1) * h, -1, "contact." + std::to_string(++count)});
  }
  std::stable_sort(ev.begin(), ev.end(),
                   [](const Event& a, const Event& b) { return a.onset < b.onset; });
  return ev;
}

double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(std::ceil(q * v.size())) - (q > 0));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

}  // namespace

json CollisionMetrics(const RunView& run, const Record& r) {
  const Scenario& s = run.scenario;
  const RecordLayout& L = r.layout;
  const int n = L.n;
  const double h = s.timestep;
  const double guard = s.detection.guard;
  const long from = std::max<long>(1, std::lround(s.metrics_from / h));
  const std::vector<Event> ev = Events(run, r);
  auto t_of = [&](long k) { return k * h; };
  // Row k's truth is tau_ext of row k - 1 (alignment above); event membership by t_{k-1}.
  auto truth = [&](long k, int j) { return r.At(k - 1, L.tau_ext + j); };
  std::vector<char> free(r.rows, 0);
  for (long k = from; k < r.rows; ++k) {
    const double t = t_of(k - 1);
    bool in = false;
    for (const Event& e : ev) in |= t >= e.onset && t < e.end + guard;
    free[k] = !in;
  }
  long n_free = 0;
  for (long k = 0; k < r.rows; ++k) n_free += free[k];
  const double free_minutes = n_free * h / 60.0;

  json windows = json::array();
  for (const Event& e : ev)
    windows.push_back({{"source", e.source},
                       {"onset", e.onset},
                       {"end", e.end},
                       {"joint", e.joint >= 0 ? json(e.joint + 1) : json(nullptr)}});
  json out;
  out["events"] = ev.size();
  out["event_free_s"] = n_free * h;
  out["guard_s"] = guard;
  out["windows"] = windows;
  json observers = json::object();
  for (size_t i = 0; i < L.observer_ids.size(); ++i) {
    const int col = L.tau_ext_hat[i];
    auto est = [&](long k, int j) { return r.At(k, col + j); };
    // thresholds
    std::vector<double> thr(n, NAN);
    for (int j = 0; j < n; ++j) {
      if (s.detection.threshold.size() == n) {
        thr[j] = s.detection.threshold[j];
        continue;
      }
      std::vector<double> a;
      a.reserve(n_free);
      for (long k = 0; k < r.rows; ++k)
        if (free[k]) a.push_back(std::fabs(est(k, j)));
      thr[j] = Quantile(std::move(a), s.detection.quantile);
      if (!(thr[j] > 0)) thr[j] = NAN;
    }
    auto score = [&](long k) {
      double sc = 0;
      for (int j = 0; j < n; ++j) sc = std::fmax(sc, std::fabs(est(k, j)) / thr[j]);
      return sc;
    };
    const bool usable = std::all_of(thr.begin(), thr.end(), [](double x) { return x > 0; });
    // false alarms
    long edges = 0;
    bool prev = false;
    std::vector<double> free_scores;
    free_scores.reserve(n_free);
    for (long k = from; k < r.rows; ++k) {
      const double sc = usable ? score(k) : NAN;
      const bool alarm = sc > 1;
      if (free[k]) {
        if (alarm && !prev) ++edges;
        free_scores.push_back(sc);
      }
      prev = alarm;
    }
    std::sort(free_scores.begin(), free_scores.end());
    // events
    std::vector<double> delays, event_scores;
    std::vector<double> joint_delay_sum(n, 0), joint_delay_n(n, 0);
    std::vector<double> err_max(n, 0), err_sq(n, 0);
    long err_rows = 0;
    int detected = 0, isolated = 0, scored = 0;
    json per_event = json::array();
    for (const Event& e : ev) {
      const long k0 = std::max(from, std::lround(e.onset / h) + 1);
      const long k_end = std::min(r.rows, std::lround(e.end / h) + 1);
      const long k_det = std::min(r.rows, std::lround((e.end + guard) / h) + 1);
      if (k0 >= k_end) continue;  // before the metrics window
      ++scored;
      double delay = NAN, best = 0;
      std::vector<double> peak_true(n, 0), peak_est(n, 0), jd(n, NAN);
      for (long k = k0; k < k_det; ++k) {
        const double sc = usable ? score(k) : NAN;
        best = std::fmax(best, sc);
        if (sc > 1 && std::isnan(delay)) delay = t_of(k) - e.onset;
        for (int j = 0; j < n; ++j) {
          peak_est[j] = std::fmax(peak_est[j], std::fabs(est(k, j)));
          if (std::isnan(jd[j]) && std::fabs(est(k, j)) > thr[j]) jd[j] = t_of(k) - e.onset;
          if (k < k_end) peak_true[j] = std::fmax(peak_true[j], std::fabs(truth(k, j)));
        }
      }
      for (long k = k0; k < k_end; ++k, ++err_rows)
        for (int j = 0; j < n; ++j) {
          const double d = est(k, j) - truth(k, j);
          err_max[j] = std::fmax(err_max[j], std::fabs(d));
          err_sq[j] += d * d;
        }
      const int true_joint = static_cast<int>(std::max_element(peak_true.begin(), peak_true.end()) -
                                              peak_true.begin());
      const int est_joint =
          static_cast<int>(std::max_element(peak_est.begin(), peak_est.end()) - peak_est.begin());
      isolated += true_joint == est_joint;
      // joints the event acts on: its joint, or those with >= 10 % of the largest true peak
      for (int j = 0; j < n; ++j) {
        const bool acts = e.joint >= 0 ? j == e.joint : peak_true[j] >= 0.1 * peak_true[true_joint];
        if (acts && std::isfinite(jd[j])) joint_delay_sum[j] += jd[j], joint_delay_n[j] += 1;
      }
      event_scores.push_back(best);
      if (std::isfinite(delay)) ++detected, delays.push_back(delay);
      per_event.push_back(
          {{"onset", e.onset}, {"delay", Num(delay)}, {"isolated", true_joint == est_joint}});
    }
    // AUC (Mann-Whitney) and ROC at fixed false-positive rates
    double auc = NAN;
    if (usable && !free_scores.empty() && !event_scores.empty()) {
      double wins = 0;
      for (double es : event_scores) {
        const auto lo = std::lower_bound(free_scores.begin(), free_scores.end(), es);
        const auto hi = std::upper_bound(free_scores.begin(), free_scores.end(), es);
        wins += (lo - free_scores.begin()) + 0.5 * (hi - lo);
      }
      auc = wins / (static_cast<double>(event_scores.size()) * free_scores.size());
    }
    json roc_fpr = json::array(), roc_tpr = json::array(), roc_c = json::array();
    if (usable && !free_scores.empty() && !event_scores.empty()) {
      for (double fpr : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 0.0}) {
        // c: the smallest threshold scale with at most fpr of event-free rows above it
        const size_t above = static_cast<size_t>(std::floor(fpr * free_scores.size()));
        const double c =
            free_scores[free_scores.size() - 1 - std::min(above, free_scores.size() - 1)];
        double tp = 0;
        for (double es : event_scores) tp += es > c;
        roc_fpr.push_back(fpr);
        roc_c.push_back(c);
        roc_tpr.push_back(tp / event_scores.size());
      }
    }
    std::vector<double> jd_mean(n), rms(n);
    for (int j = 0; j < n; ++j) {
      jd_mean[j] = joint_delay_n[j] > 0 ? joint_delay_sum[j] / joint_delay_n[j] : NAN;
      rms[j] = err_rows > 0 ? std::sqrt(err_sq[j] / err_rows) : NAN;
    }
    double delay_mean = NAN, delay_max = NAN;
    if (!delays.empty()) {
      delay_mean = 0;
      for (double d : delays) delay_mean += d / delays.size();
      delay_max = *std::max_element(delays.begin(), delays.end());
    }
    const Observer& o = *run.observers[i];
    json m;
    m["estimate"] = o.ExternalTorqueResidual() ? "residual" : "tau_hat - tau_applied";
    m["threshold_from"] = s.detection.threshold.size() == n ? "fixed" : "quantile";
    m["threshold"] = Vec(thr);
    m["events_scored"] = scored;
    m["detected"] = detected;
    m["detection_rate"] = Num(scored ? static_cast<double>(detected) / scored : NAN);
    m["delay_mean_s"] = Num(delay_mean);
    m["delay_max_s"] = Num(delay_max);
    m["delay_per_joint_s"] = Vec(jd_mean);
    m["false_alarms"] = edges;
    m["false_alarms_per_min"] = Num(free_minutes > 0 ? edges / free_minutes : NAN);
    m["auc"] = Num(auc);
    m["roc"] = {{"fpr", roc_fpr}, {"tpr", roc_tpr}, {"threshold_scale", roc_c}};
    m["isolation_rate"] = Num(scored ? static_cast<double>(isolated) / scored : NAN);
    m["ext_error_max"] = Vec(err_max);
    m["ext_error_rms"] = Vec(rms);
    m["per_event"] = per_event;
    observers[L.observer_ids[i]] = m;
  }
  out["observers"] = observers;
  return out;
}

}  // namespace armbench
