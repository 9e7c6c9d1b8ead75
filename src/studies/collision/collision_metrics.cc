#include "studies/collision/collision_metrics.h"

#include <algorithm>
#include <cmath>

#include "studies/collision/collision_events.h"
#include "studies/collision/detection_config.h"

namespace armbench {
namespace {

using json = nlohmann::json;

json Num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json Vec(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(Num(x));
  return a;
}

// An event on the estimate rows, with what it acts on.
struct Scored {
  const RowEvent* e;
  long k0, k_end, k_det;  // estimate rows: [k0, k_end) its own, [k0, k_det) its window
  std::vector<int> acts;  // acting joints (0-based), ascending
  std::vector<double> peak_own;
  bool masked = false;
  std::string masked_by;
};

std::vector<Scored> ScoredEvents(const std::vector<RowEvent>& ev, long lag, long guard_rows,
                                 long from, long rows, int n, double act_fraction) {
  std::vector<Scored> out;
  for (size_t i = 0; i < ev.size(); ++i) {
    const RowEvent& e = ev[i];
    Scored s{&e, std::max(from, e.first + lag), std::min(rows, e.end + lag), 0, {}, {}, false, ""};
    if (s.k0 >= s.k_end) continue;  // before the metrics window or past the record
    long next = rows;
    for (const RowEvent& f : ev)
      if (f.first > e.first) next = std::min(next, f.first + lag);
    s.k_det = std::max(s.k_end, std::min({rows, e.end + lag + guard_rows, next}));
    s.peak_own.assign(n, 0.0);
    for (size_t r = 0; r < e.own.size(); ++r)
      s.peak_own[r % n] = std::fmax(s.peak_own[r % n], std::fabs(e.own[r]));
    const double top = *std::max_element(s.peak_own.begin(), s.peak_own.end());
    for (int j = 0; j < n; ++j)
      if (e.joint >= 0 ? j == e.joint : top > 0 && s.peak_own[j] >= act_fraction * top)
        s.acts.push_back(j);
    out.push_back(std::move(s));
  }
  // Masked: every acting joint is an acting joint of an earlier event still acting at k0.
  for (Scored& s : out)
    for (const Scored& f : out) {
      if (&f == &s || !(f.e->first < s.e->first && s.e->first < f.e->end)) continue;
      bool all = !s.acts.empty();
      for (int j : s.acts) all = all && std::count(f.acts.begin(), f.acts.end(), j) > 0;
      if (all) s.masked = true, s.masked_by = f.e->source;
    }
  return out;
}

// 95 % Wilson score interval of a proportion x / n.
std::pair<double, double> Wilson(double x, double n) {
  if (n <= 0) return {NAN, NAN};
  const double z = 1.959963984540054, p = x / n, z2n = z * z / n;
  const double mid = (p + z2n / 2) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2n / (4 * n)) / (1 + z2n);
  return {std::max(0.0, mid - half), std::min(1.0, mid + half)};
}

}  // namespace

const std::vector<double>& ThresholdScales() {
  static const std::vector<double> scales{0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.2, 1.5, 2.0, 3.0, 5.0};
  return scales;
}

long EventBlockRows(const RunView& run, const Record& r) {
  const Scenario& s = run.scenario;
  const long from = std::max<long>(1, std::lround(s.metrics_from / s.timestep));
  const std::vector<Scored> sc = ScoredEvents(RowEvents(run, r), run.observer_torque_lag,
                                              std::lround(SectionOf<DetectionConfig>(s).guard / s.timestep), from,
                                              r.rows, r.layout.n, PlanOf(s).act_fraction);
  std::vector<long> len;
  for (const Scored& e : sc) len.push_back(e.k_det - e.k0);
  if (len.empty()) return 1;
  std::nth_element(len.begin(), len.begin() + static_cast<long>(len.size() / 2), len.end());
  return std::max(1L, len[len.size() / 2]);
}

json CollisionMetrics(const RunView& run, const Record& r) {
  return CollisionMetrics(run, r, RunCollisionFree(run, EventBlockRows(run, r)));
}

json CollisionMetrics(const RunView& run, const Record& r, const CollisionFreeRuns& free) {
  const Scenario& s = run.scenario;
  const RecordLayout& L = r.layout;
  const int n = L.n;
  const double h = s.timestep;
  const long lag = run.observer_torque_lag;
  const long from = std::max<long>(1, std::lround(s.metrics_from / h));
  const std::vector<RowEvent> ev = RowEvents(run, r);
  const std::vector<Scored> sc = ScoredEvents(ev, lag, std::lround(SectionOf<DetectionConfig>(s).guard / h), from,
                                              r.rows, n, PlanOf(s).act_fraction);
  auto truth = [&](long k, int j) { return r.At(k - lag, L.tau_ext + j); };
  // Row classes of the scored run from `from` on: 2 in an event, 1 in a guard, 0 event-free.
  std::vector<char> cls(r.rows, 0);
  for (const Scored& e : sc) {
    for (long k = e.k_end; k < e.k_det; ++k) cls[k] = std::max<char>(cls[k], 1);
    for (long k = e.k0; k < e.k_end; ++k) cls[k] = 2;
  }
  long rows_of[3] = {0, 0, 0};
  for (long k = from; k < r.rows; ++k) ++rows_of[static_cast<int>(cls[k])];

  json windows = json::array();
  for (const Scored& e : sc) {
    json acts = json::array();
    for (int j : e.acts) acts.push_back(j + 1);
    json w = {{"source", e.e->source},
              {"onset", e.e->onset},
              {"first_row", e.e->first},
              {"end_row", e.e->end},
              {"window_end_row", e.k_det - lag},
              {"joint", e.e->joint >= 0 ? json(e.e->joint + 1) : json(nullptr)},
              {"acts_on", acts},
              {"masked", e.masked}};
    if (e.masked) w["masked_by"] = e.masked_by;
    windows.push_back(w);
  }
  const double test_min = free.test_s / 60.0;
  const double blocks = free.test_s > 0 ? std::round(free.test_s / (free.block_rows * h)) : 0;
  json out;
  out["events"] = sc.size();
  out["events_masked"] =
      std::count_if(sc.begin(), sc.end(), [](const Scored& e) { return e.masked; });
  out["event_rows"] = rows_of[2];
  out["guard_rows"] = rows_of[1];
  out["event_free_rows"] = rows_of[0];
  out["event_free_s"] = rows_of[0] * h;
  out["guard_s"] = SectionOf<DetectionConfig>(s).guard;
  out["act_fraction"] = PlanOf(s).act_fraction;
  out["calibration"] = {{"runs", free.calibration_seeds.size()},
                        {"seeds", free.calibration_seeds},
                        {"scored_s", free.calibration_s}};
  out["test"] = {{"runs", free.test_seeds.size()},
                 {"seeds", free.test_seeds},
                 {"scored_s", free.test_s},
                 {"block_s", free.block_rows * h},
                 {"blocks", blocks}};
  out["threshold_scales"] = ThresholdScales();
  out["windows"] = windows;
  json observers = json::object();
  for (size_t i = 0; i < L.observer_ids.size(); ++i) {
    const int col = L.tau_ext_hat[i];
    auto est = [&](long k, int j) { return r.At(k, col + j); };
    const std::vector<double>& thr = free.threshold[i];
    const bool usable = std::all_of(thr.begin(), thr.end(), [](double x) { return x > 0; });
    auto ratio = [&](long k, int j) { return std::fabs(est(k, j)) / thr[j]; };
    const std::vector<double>& scales = ThresholdScales();
    const size_t ns = scales.size();
    std::vector<double> det_n(ns, 0), delay_sum(ns, 0), censored_sum(ns, 0);
    std::vector<double> delays, event_scores, joint_delay_sum(n, 0), joint_delay_n(n, 0);
    int scored = 0, detected = 0, iso_largest = 0, iso_link = 0;
    json per_event = json::array();
    for (const Scored& e : sc) {
      if (e.masked) continue;
      ++scored;
      // First row above each scale on an acting joint; the window's score over all joints.
      std::vector<double> first_above(ns, NAN), jd(n, NAN), peak_est(n, 0);
      double best = 0;
      for (long k = e.k0; k < e.k_det; ++k) {
        double acting = 0;
        for (int j : e.acts) acting = std::fmax(acting, usable ? ratio(k, j) : NAN);
        for (size_t c = 0; c < ns; ++c)
          if (std::isnan(first_above[c]) && acting > scales[c]) first_above[c] = k * h - e.e->onset;
        for (int j = 0; j < n; ++j) {
          const double x = usable ? ratio(k, j) : NAN;
          best = std::fmax(best, x);
          peak_est[j] = std::fmax(peak_est[j], std::fabs(est(k, j)));
          if (std::isnan(jd[j]) && x > 1) jd[j] = k * h - e.e->onset;
        }
      }
      if (!usable) best = NAN;
      const double window_s = e.k_det * h - e.e->onset;
      for (size_t c = 0; c < ns; ++c) {
        const bool hit = std::isfinite(first_above[c]);
        det_n[c] += hit;
        delay_sum[c] += hit ? first_above[c] : 0;
        censored_sum[c] += hit ? first_above[c] : window_s;
      }
      const size_t one =
          static_cast<size_t>(std::find(scales.begin(), scales.end(), 1.0) - scales.begin());
      const double delay = first_above[one];
      for (int j : e.acts)
        if (std::isfinite(jd[j])) joint_delay_sum[j] += jd[j], joint_delay_n[j] += 1;
      // Isolation.
      const int true_largest = static_cast<int>(
          std::max_element(e.peak_own.begin(), e.peak_own.end()) - e.peak_own.begin());
      const int est_largest =
          static_cast<int>(std::max_element(peak_est.begin(), peak_est.end()) - peak_est.begin());
      const int true_link = e.acts.empty() ? -1 : e.acts.back();
      int est_link = -1;
      for (int j = 0; j < n; ++j)
        if (usable && peak_est[j] > thr[j]) est_link = j;
      iso_largest += true_largest == est_largest;
      iso_link += true_link >= 0 && true_link == est_link;
      event_scores.push_back(best);
      if (std::isfinite(delay)) ++detected, delays.push_back(delay);
      per_event.push_back({{"source", e.e->source},
                           {"onset", e.e->onset},
                           {"delay", Num(delay)},
                           {"score", Num(best)},
                           {"isolated", true_largest == est_largest},
                           {"link", true_link + 1},
                           {"link_estimated", est_link >= 0 ? json(est_link + 1) : json(nullptr)}});
    }
    // False alarms over the test blocks, per scale.
    std::vector<double> neg = free.block_score[i];
    const bool neg_ok =
        usable && !neg.empty() &&
        std::none_of(neg.begin(), neg.end(), [](double x) { return std::isnan(x); });
    std::sort(neg.begin(), neg.end());
    json curve = json::array();
    double fa_rate = NAN, fa_lo = NAN, fa_hi = NAN, fa_blocks = NAN;
    for (size_t c = 0; c < ns; ++c) {
      double above = NAN, rate = NAN, lo = NAN, hi = NAN;
      if (neg_ok && test_min > 0) {
        above =
            static_cast<double>(neg.end() - std::upper_bound(neg.begin(), neg.end(), scales[c]));
        const auto w = Wilson(above, static_cast<double>(neg.size()));
        const double per_min = static_cast<double>(neg.size()) / test_min;
        rate = above / test_min, lo = w.first * per_min, hi = w.second * per_min;
      }
      if (scales[c] == 1.0) fa_rate = rate, fa_lo = lo, fa_hi = hi, fa_blocks = above;
      curve.push_back(
          {{"scale", scales[c]},
           {"detection_rate", Num(scored && usable ? det_n[c] / scored : NAN)},
           {"delay_mean_s", Num(det_n[c] > 0 && usable ? delay_sum[c] / det_n[c] : NAN)},
           {"delay_with_misses_s", Num(scored && usable ? censored_sum[c] / scored : NAN)},
           {"false_alarms_per_min", Num(rate)},
           {"false_alarms_per_min_ci95", {Num(lo), Num(hi)}}});
    }
    // AUC (Mann-Whitney) and ROC at fixed false-positive rates, negatives the test blocks.
    double auc = NAN;
    json roc_fpr = json::array(), roc_tpr = json::array(), roc_c = json::array();
    const bool pos_ok =
        !event_scores.empty() && std::none_of(event_scores.begin(), event_scores.end(),
                                              [](double x) { return std::isnan(x); });
    if (neg_ok && pos_ok) {
      double wins = 0;
      for (double es : event_scores) {
        const auto lo = std::lower_bound(neg.begin(), neg.end(), es);
        const auto hi = std::upper_bound(neg.begin(), neg.end(), es);
        wins += static_cast<double>(lo - neg.begin()) + 0.5 * static_cast<double>(hi - lo);
      }
      auc = wins / (static_cast<double>(event_scores.size()) * static_cast<double>(neg.size()));
      for (double fpr : {1e-1, 5e-2, 1e-2, 0.0}) {
        // c: the smallest scale with at most fpr of the blocks above it
        const size_t above = static_cast<size_t>(std::floor(fpr * static_cast<double>(neg.size())));
        const double c = neg[neg.size() - 1 - std::min(above, neg.size() - 1)];
        double tp = 0;
        for (double es : event_scores) tp += es > c;
        roc_fpr.push_back(fpr);
        roc_c.push_back(c);
        roc_tpr.push_back(tp / static_cast<double>(event_scores.size()));
      }
    }
    // External-torque error over the union of the events' estimate rows.
    std::vector<double> err_max(n, 0), err_sq(n, 0);
    long err_rows = 0;
    for (long k = from; k < r.rows; ++k) {
      if (cls[k] != 2) continue;
      ++err_rows;
      for (int j = 0; j < n; ++j) {
        const double d = est(k, j) - truth(k, j);
        err_max[j] = std::fmax(err_max[j], std::fabs(d));
        err_sq[j] += d * d;
      }
    }
    // Alarm onsets in the scored run's event-free rows (in-sample, for reference).
    long free_onsets = 0;
    bool prev = false;
    for (long k = from; k < r.rows && usable; ++k) {
      double x = 0;
      for (int j = 0; j < n; ++j) x = std::fmax(x, ratio(k, j));
      const bool alarm = x > 1;
      free_onsets += cls[k] == 0 && alarm && !prev;
      prev = alarm;
    }
    std::vector<double> jd_mean(n), rms(n);
    for (int j = 0; j < n; ++j) {
      jd_mean[j] = joint_delay_n[j] > 0 ? joint_delay_sum[j] / joint_delay_n[j] : NAN;
      rms[j] = err_rows > 0 ? std::sqrt(err_sq[j] / err_rows) : NAN;
      if (std::isnan(est(r.rows - 1, j))) err_max[j] = rms[j] = NAN;  // a diverged observer
    }
    double delay_mean = NAN, delay_max = NAN;
    if (!delays.empty()) {
      delay_mean = 0;
      for (double d : delays) delay_mean += d / static_cast<double>(delays.size());
      delay_max = *std::max_element(delays.begin(), delays.end());
    }
    const Observer& o = *run.observers[i];
    json m;
    m["estimate"] = o.ExternalTorqueResidual() ? "residual" : "tau_hat - tau_applied";
    m["threshold_from"] = SectionOf<DetectionConfig>(s).threshold.size() == n ? "fixed"
                          : PlanOf(s).spread > 0            ? "calibration spread"
                                                            : "calibration quantile";
    m["threshold"] = Vec(thr);
    m["events_scored"] = scored;
    m["detected"] = detected;
    m["detection_rate"] = Num(scored && usable ? static_cast<double>(detected) / scored : NAN);
    m["delay_mean_s"] = Num(delay_mean);
    m["delay_max_s"] = Num(delay_max);
    m["delay_per_joint_s"] = Vec(jd_mean);
    m["false_alarms"] = Num(fa_blocks);
    m["false_alarms_per_min"] = Num(fa_rate);
    m["false_alarms_per_min_ci95"] = {Num(fa_lo), Num(fa_hi)};
    m["false_alarm_onsets"] = neg_ok ? json(free.alarm_onsets[i]) : json(nullptr);
    m["event_free_alarm_onsets"] = usable ? json(free_onsets) : json(nullptr);
    m["auc"] = Num(auc);
    m["roc"] = {{"fpr", roc_fpr}, {"tpr", roc_tpr}, {"threshold_scale", roc_c}};
    m["operating_curve"] = curve;
    m["isolation_rate"] = Num(scored && usable ? static_cast<double>(iso_largest) / scored : NAN);
    m["link_isolation_rate"] = Num(scored && usable ? static_cast<double>(iso_link) / scored : NAN);
    m["ext_error_max"] = Vec(err_max);
    m["ext_error_rms"] = Vec(rms);
    m["per_event"] = per_event;
    observers[L.observer_ids[i]] = m;
  }
  out["observers"] = observers;
  return out;
}

}  // namespace armbench
