// SPDX-License-Identifier: MIT
#include "studies/collision/collision_metrics.h"

#include <algorithm>
#include <cmath>

#include "studies/collision/collision_events.h"
#include "studies/collision/detection_config.h"

namespace armbench {
namespace {

using json = nlohmann::json;

json FiniteOrNull(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json NumberArray(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(FiniteOrNull(x));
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
  const std::vector<Scored> sc =
      ScoredEvents(RowEvents(run, r), run.observer_torque_lag,
                   std::lround(SectionOf<DetectionConfig>(s).guard / s.timestep), from, r.rows,
                   r.layout.n, PlanOf(s).act_fraction);
  std::vector<long> len;
  for (const Scored& e : sc) len.push_back(e.k_det - e.k0);
  if (len.empty()) return 1;
  std::nth_element(len.begin(), len.begin() + static_cast<long>(len.size() / 2), len.end());
  return std::max(1L, len[len.size() / 2]);
}

json CollisionMetrics(const RunView& run, const Record& r) {
  return CollisionMetrics(run, r, RunCollisionFree(run, EventBlockRows(run, r)));
}

namespace {

// Row classes of the scored run from `from` on: 2 in an event, 1 in a guard, 0 event-free.
std::vector<char> RowClasses(const std::vector<Scored>& sc, long rows) {
  std::vector<char> cls(rows, 0);
  for (const Scored& e : sc) {
    for (long k = e.k_end; k < e.k_det; ++k) cls[k] = std::max<char>(cls[k], 1);
    for (long k = e.k0; k < e.k_end; ++k) cls[k] = 2;
  }
  return cls;
}

json EventWindows(const std::vector<Scored>& sc, long lag) {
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
  return windows;
}

// What the scored run and the event-free runs hold, before any observer is scored.
json RunSummary(const Scenario& s, const std::vector<Scored>& sc, const std::vector<char>& cls,
                long from, const CollisionFreeRuns& free) {
  const double h = s.timestep;
  long rows_of[3] = {0, 0, 0};
  for (long k = from; k < static_cast<long>(cls.size()); ++k) ++rows_of[static_cast<int>(cls[k])];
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
  return out;
}

// One observer's estimate in the scored run, with its per-joint detection threshold.
struct ObserverView {
  const Record& r;
  const std::vector<Scored>& sc;
  const std::vector<char>& cls;  // RowClasses
  long from;
  double h;
  int n;
  int col;  // its first tau_ext_hat column
  const std::vector<double>& thr;
  bool usable;  // every threshold positive
  double Est(long k, int j) const { return r.At(k, col + j); }
  double Ratio(long k, int j) const { return std::fabs(Est(k, j)) / thr[j]; }
};

// One event window scanned: the first row above each threshold scale on an acting joint, the
// first above threshold per joint, the peak estimate per joint, the window's score (all joints).
struct WindowScan {
  std::vector<double> first_above, jd, peak_est;
  double best = 0;
};

WindowScan ScanWindow(const ObserverView& v, const Scored& e) {
  const std::vector<double>& scales = ThresholdScales();
  const size_t ns = scales.size();
  WindowScan w{std::vector<double>(ns, NAN), std::vector<double>(v.n, NAN),
               std::vector<double>(v.n, 0), 0};
  for (long k = e.k0; k < e.k_det; ++k) {
    double acting = 0;
    for (int j : e.acts) acting = std::fmax(acting, v.usable ? v.Ratio(k, j) : NAN);
    for (size_t c = 0; c < ns; ++c)
      if (std::isnan(w.first_above[c]) && acting > scales[c])
        w.first_above[c] = k * v.h - e.e->onset;
    for (int j = 0; j < v.n; ++j) {
      const double x = v.usable ? v.Ratio(k, j) : NAN;
      w.best = std::fmax(w.best, x);
      w.peak_est[j] = std::fmax(w.peak_est[j], std::fabs(v.Est(k, j)));
      if (std::isnan(w.jd[j]) && x > 1) w.jd[j] = k * v.h - e.e->onset;
    }
  }
  if (!v.usable) w.best = NAN;
  return w;
}

// Detection, delay and isolation summed over the unmasked events.
struct EventTally {
  std::vector<double> det_n, delay_sum, censored_sum;  // per threshold scale
  std::vector<double> delays, event_scores, joint_delay_sum, joint_delay_n;
  int scored = 0, detected = 0, iso_largest = 0, iso_link = 0;
  json per_event = json::array();
};

void TallyEvent(const ObserverView& v, const Scored& e, EventTally& t) {
  const std::vector<double>& scales = ThresholdScales();
  const WindowScan w = ScanWindow(v, e);
  ++t.scored;
  const double window_s = e.k_det * v.h - e.e->onset;
  for (size_t c = 0; c < scales.size(); ++c) {
    const bool hit = std::isfinite(w.first_above[c]);
    t.det_n[c] += hit;
    t.delay_sum[c] += hit ? w.first_above[c] : 0;
    t.censored_sum[c] += hit ? w.first_above[c] : window_s;
  }
  const size_t one =
      static_cast<size_t>(std::find(scales.begin(), scales.end(), 1.0) - scales.begin());
  const double delay = w.first_above[one];
  for (int j : e.acts)
    if (std::isfinite(w.jd[j])) t.joint_delay_sum[j] += w.jd[j], t.joint_delay_n[j] += 1;
  // Isolation: the joint with the largest true torque, and the outermost acting link.
  const int true_largest =
      static_cast<int>(std::max_element(e.peak_own.begin(), e.peak_own.end()) - e.peak_own.begin());
  const int est_largest =
      static_cast<int>(std::max_element(w.peak_est.begin(), w.peak_est.end()) - w.peak_est.begin());
  const int true_link = e.acts.empty() ? -1 : e.acts.back();
  int est_link = -1;
  for (int j = 0; j < v.n; ++j)
    if (v.usable && w.peak_est[j] > v.thr[j]) est_link = j;
  t.iso_largest += true_largest == est_largest;
  t.iso_link += true_link >= 0 && true_link == est_link;
  t.event_scores.push_back(w.best);
  if (std::isfinite(delay)) ++t.detected, t.delays.push_back(delay);
  t.per_event.push_back({{"source", e.e->source},
                         {"onset", e.e->onset},
                         {"delay", FiniteOrNull(delay)},
                         {"score", FiniteOrNull(w.best)},
                         {"isolated", true_largest == est_largest},
                         {"link", true_link + 1},
                         {"link_estimated", est_link >= 0 ? json(est_link + 1) : json(nullptr)}});
}

EventTally TallyEvents(const ObserverView& v) {
  const size_t ns = ThresholdScales().size();
  EventTally t;
  t.det_n.assign(ns, 0), t.delay_sum.assign(ns, 0), t.censored_sum.assign(ns, 0);
  t.joint_delay_sum.assign(v.n, 0), t.joint_delay_n.assign(v.n, 0);
  for (const Scored& e : v.sc)
    if (!e.masked) TallyEvent(v, e, t);
  return t;
}

// False alarms over the test blocks, per scale; the values at scale 1 kept apart.
struct FalseAlarms {
  std::vector<double> neg;  // the test blocks' scores, ascending
  bool neg_ok = false;      // usable and none missing
  json curve = json::array();
  double rate = NAN, lo = NAN, hi = NAN, blocks = NAN;
};

FalseAlarms FalseAlarmCurve(const ObserverView& v, const EventTally& t,
                            const std::vector<double>& block_score, double test_min) {
  const std::vector<double>& scales = ThresholdScales();
  FalseAlarms f;
  f.neg = block_score;
  f.neg_ok = v.usable && !f.neg.empty() &&
             std::none_of(f.neg.begin(), f.neg.end(), [](double x) { return std::isnan(x); });
  std::sort(f.neg.begin(), f.neg.end());
  const std::vector<double>& neg = f.neg;
  for (size_t c = 0; c < scales.size(); ++c) {
    double above = NAN, rate = NAN, lo = NAN, hi = NAN;
    if (f.neg_ok && test_min > 0) {
      above = static_cast<double>(neg.end() - std::upper_bound(neg.begin(), neg.end(), scales[c]));
      const auto w = Wilson(above, static_cast<double>(neg.size()));
      const double per_min = static_cast<double>(neg.size()) / test_min;
      rate = above / test_min, lo = w.first * per_min, hi = w.second * per_min;
    }
    if (scales[c] == 1.0) f.rate = rate, f.lo = lo, f.hi = hi, f.blocks = above;
    const bool ok = t.scored && v.usable;
    f.curve.push_back(
        {{"scale", scales[c]},
         {"detection_rate", FiniteOrNull(ok ? t.det_n[c] / t.scored : NAN)},
         {"delay_mean_s",
          FiniteOrNull(t.det_n[c] > 0 && v.usable ? t.delay_sum[c] / t.det_n[c] : NAN)},
         {"delay_with_misses_s", FiniteOrNull(ok ? t.censored_sum[c] / t.scored : NAN)},
         {"false_alarms_per_min", FiniteOrNull(rate)},
         {"false_alarms_per_min_ci95", {FiniteOrNull(lo), FiniteOrNull(hi)}}});
  }
  return f;
}

// AUC (Mann-Whitney) and ROC at fixed false-positive rates, negatives the test blocks.
json AucAndRoc(const FalseAlarms& f, const std::vector<double>& event_scores, double* auc) {
  const std::vector<double>& neg = f.neg;
  *auc = NAN;
  json roc_fpr = json::array(), roc_tpr = json::array(), roc_c = json::array();
  const bool pos_ok =
      !event_scores.empty() && std::none_of(event_scores.begin(), event_scores.end(),
                                            [](double x) { return std::isnan(x); });
  if (f.neg_ok && pos_ok) {
    double wins = 0;
    for (double es : event_scores) {
      const auto lo = std::lower_bound(neg.begin(), neg.end(), es);
      const auto hi = std::upper_bound(neg.begin(), neg.end(), es);
      wins += static_cast<double>(lo - neg.begin()) + 0.5 * static_cast<double>(hi - lo);
    }
    *auc = wins / (static_cast<double>(event_scores.size()) * static_cast<double>(neg.size()));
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
  return {{"fpr", roc_fpr}, {"tpr", roc_tpr}, {"threshold_scale", roc_c}};
}

// External-torque error over the union of the events' estimate rows (NaN for a diverged
// observer).
void ExternalTorqueError(const ObserverView& v, long lag, std::vector<double>* err_max,
                         std::vector<double>* rms) {
  std::vector<double> err_sq(v.n, 0);
  err_max->assign(v.n, 0);
  rms->assign(v.n, 0);
  long err_rows = 0;
  for (long k = v.from; k < v.r.rows; ++k) {
    if (v.cls[k] != 2) continue;
    ++err_rows;
    for (int j = 0; j < v.n; ++j) {
      const double d = v.Est(k, j) - v.r.At(k - lag, v.r.layout.tau_ext + j);
      (*err_max)[j] = std::fmax((*err_max)[j], std::fabs(d));
      err_sq[j] += d * d;
    }
  }
  for (int j = 0; j < v.n; ++j) {
    (*rms)[j] = err_rows > 0 ? std::sqrt(err_sq[j] / err_rows) : NAN;
    if (std::isnan(v.Est(v.r.rows - 1, j))) (*err_max)[j] = (*rms)[j] = NAN;
  }
}

// Alarm onsets in the scored run's event-free rows (in-sample, for reference).
long EventFreeAlarmOnsets(const ObserverView& v) {
  long onsets = 0;
  bool prev = false;
  for (long k = v.from; k < v.r.rows && v.usable; ++k) {
    double x = 0;
    for (int j = 0; j < v.n; ++j) x = std::fmax(x, v.Ratio(k, j));
    const bool alarm = x > 1;
    onsets += v.cls[k] == 0 && alarm && !prev;
    prev = alarm;
  }
  return onsets;
}

json ObserverDetection(const RunView& run, const ObserverView& v, const CollisionFreeRuns& free,
                       size_t i) {
  const Scenario& s = run.scenario;
  const EventTally t = TallyEvents(v);
  const FalseAlarms fa = FalseAlarmCurve(v, t, free.block_score[i], free.test_s / 60.0);
  double auc = NAN;
  const json roc = AucAndRoc(fa, t.event_scores, &auc);
  std::vector<double> err_max, rms;
  ExternalTorqueError(v, run.observer_torque_lag, &err_max, &rms);
  std::vector<double> jd_mean(v.n);
  for (int j = 0; j < v.n; ++j)
    jd_mean[j] = t.joint_delay_n[j] > 0 ? t.joint_delay_sum[j] / t.joint_delay_n[j] : NAN;
  double delay_mean = NAN, delay_max = NAN;
  if (!t.delays.empty()) {
    delay_mean = 0;
    for (double d : t.delays) delay_mean += d / static_cast<double>(t.delays.size());
    delay_max = *std::max_element(t.delays.begin(), t.delays.end());
  }
  const bool rated = t.scored && v.usable;
  const Observer& o = *run.observers[i];
  json m;
  m["estimate"] = o.ExternalTorqueResidual() ? "residual" : "tau_hat - tau_applied";
  m["threshold_from"] = SectionOf<DetectionConfig>(s).threshold.size() == v.n ? "fixed"
                        : PlanOf(s).spread > 0                                ? "calibration spread"
                                               : "calibration quantile";
  m["threshold"] = NumberArray(v.thr);
  m["events_scored"] = t.scored;
  m["detected"] = t.detected;
  m["detection_rate"] = FiniteOrNull(rated ? static_cast<double>(t.detected) / t.scored : NAN);
  m["delay_mean_s"] = FiniteOrNull(delay_mean);
  m["delay_max_s"] = FiniteOrNull(delay_max);
  m["delay_per_joint_s"] = NumberArray(jd_mean);
  m["false_alarms"] = FiniteOrNull(fa.blocks);
  m["false_alarms_per_min"] = FiniteOrNull(fa.rate);
  m["false_alarms_per_min_ci95"] = {FiniteOrNull(fa.lo), FiniteOrNull(fa.hi)};
  m["false_alarm_onsets"] = fa.neg_ok ? json(free.alarm_onsets[i]) : json(nullptr);
  m["event_free_alarm_onsets"] = v.usable ? json(EventFreeAlarmOnsets(v)) : json(nullptr);
  m["auc"] = FiniteOrNull(auc);
  m["roc"] = roc;
  m["operating_curve"] = fa.curve;
  m["isolation_rate"] = FiniteOrNull(rated ? static_cast<double>(t.iso_largest) / t.scored : NAN);
  m["link_isolation_rate"] = FiniteOrNull(rated ? static_cast<double>(t.iso_link) / t.scored : NAN);
  m["ext_error_max"] = NumberArray(err_max);
  m["ext_error_rms"] = NumberArray(rms);
  m["per_event"] = t.per_event;
  return m;
}

}  // namespace

json CollisionMetrics(const RunView& run, const Record& r, const CollisionFreeRuns& free) {
  const Scenario& s = run.scenario;
  const RecordLayout& L = r.layout;
  const double h = s.timestep;
  const long lag = run.observer_torque_lag;
  const long from = std::max<long>(1, std::lround(s.metrics_from / h));
  const std::vector<RowEvent> ev = RowEvents(run, r);
  const std::vector<Scored> sc =
      ScoredEvents(ev, lag, std::lround(SectionOf<DetectionConfig>(s).guard / h), from, r.rows, L.n,
                   PlanOf(s).act_fraction);
  const std::vector<char> cls = RowClasses(sc, r.rows);
  json out = RunSummary(s, sc, cls, from, free);
  out["windows"] = EventWindows(sc, lag);
  json observers = json::object();
  for (size_t i = 0; i < L.observer_ids.size(); ++i) {
    const std::vector<double>& thr = free.threshold[i];
    const bool usable = std::all_of(thr.begin(), thr.end(), [](double x) { return x > 0; });
    const ObserverView v{r, sc, cls, from, h, L.n, L.tau_ext_hat[i], thr, usable};
    observers[L.observer_ids[i]] = ObserverDetection(run, v, free, i);
  }
  out["observers"] = observers;
  return out;
}

}  // namespace armbench
