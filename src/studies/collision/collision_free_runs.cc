// SPDX-License-Identifier: MIT
#include "studies/collision/collision_free_runs.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "runner/initial_perturbation.h"
#include "runner/runner.h"
#include "studies/collision/detection_config.h"
#include "studies/roundoff_check.h"

namespace armbench {
namespace {

// The scenario without disturbances: the plain plant, no events, a seed and length of its own.
Scenario CollisionFree(const Scenario& s, double duration, std::uint64_t seed) {
  Scenario c = s;
  c.disturbances.clear();
  MutableSectionOf<DetectionConfig>(c) = DetectionConfig{};
  MutableSectionOf<RoundoffCheckConfig>(c).runs = 0;
  c.ensemble = false, c.seeds = 1;
  c.variants = nullptr, c.sweep = nullptr;
  c.duration = duration > 0 ? duration : s.duration;
  c.steps = std::lround(c.duration / c.timestep);
  c.seed = seed;
  return c;
}

// |estimate_j| per observer and joint from metrics.from on, kept for the quantile.
class CalibrationSamples : public RowAccumulator {
 public:
  CalibrationSamples(const RecordLayout& L, long from, long rows,
                     std::vector<std::vector<std::vector<double>>>* out)
      : L_(L), from_(from), out_(out) {
    out_->resize(L.observer_ids.size(), std::vector<std::vector<double>>(L.n));
    for (auto& o : *out_)
      for (auto& j : o) j.reserve(j.size() + static_cast<size_t>(std::max(0L, rows - from)));
  }
  void Add(long k, const double* row) override {
    if (k < from_) return;
    for (size_t i = 0; i < L_.tau_ext_hat.size(); ++i)
      for (int j = 0; j < L_.n; ++j) (*out_)[i][j].push_back(std::fabs(row[L_.tau_ext_hat[i] + j]));
  }

 private:
  const RecordLayout& L_;
  long from_;
  std::vector<std::vector<std::vector<double>>>* out_;
};

// Block maxima of the score and alarm onsets at the thresholds, per observer.
class TestBlocks : public RowAccumulator {
 public:
  TestBlocks(const RecordLayout& L, long from, long block, CollisionFreeRuns* out)
      : L_(L),
        from_(from),
        block_(block),
        out_(out),
        current_(L.observer_ids.size(), 0),
        prev_(L.observer_ids.size(), 0) {}
  void Add(long k, const double* row) override {
    if (k < from_) return;
    const bool block_end = (k - from_ + 1) % block_ == 0;
    for (size_t i = 0; i < L_.tau_ext_hat.size(); ++i) {
      double score = 0;
      for (int j = 0; j < L_.n; ++j)
        score = std::fmax(score, std::fabs(row[L_.tau_ext_hat[i] + j]) / out_->threshold[i][j]);
      if (std::isnan(row[L_.tau_ext_hat[i]])) score = NAN;  // a diverged observer
      current_[i] =
          std::isnan(score) || std::isnan(current_[i]) ? NAN : std::fmax(current_[i], score);
      const char alarm = score > 1;
      out_->alarm_onsets[i] += alarm && !prev_[i];
      prev_[i] = alarm;
      if (block_end) {
        out_->block_score[i].push_back(current_[i]);  // reserved: no allocation
        current_[i] = 0;
      }
    }
  }

 private:
  const RecordLayout& L_;
  long from_, block_;
  CollisionFreeRuns* out_;
  std::vector<double> current_;
  std::vector<char> prev_;
};

PreparedRun PrepareCollisionFree(const Scenario& c) {
  PreparedRun p = PrepareRun(c);
  std::vector<std::string> ids;
  for (const auto& o : c.observers) ids.push_back(o.id);
  // The external-torque columns without disturbances: truth 0, each observer's estimate.
  p.record_layout = RecordLayout::Make(c.n, ids, p.controller->SignalNames(), true);
  return p;
}

}  // namespace

CollisionPlan PlanOf(const Scenario& s) {
  const DetectionConfig& d = SectionOf<DetectionConfig>(s);
  return CollisionPlan{d.calibration_runs, d.calibration_duration, d.test_runs,
                       d.test_duration,    d.spread,               d.act_fraction};
}

std::uint64_t CollisionFreeSeed(std::uint64_t scored_seed, int role, int index) {
  // The splitmix64 mixing of the initial perturbation's seeds, on a stream of this role.
  const std::uint64_t h =
      PerturbationSeed(scored_seed ^ (static_cast<std::uint64_t>(role) << 56), index + 1);
  return (1ULL << 52) | (h & ((1ULL << 52) - 1));
}

double ThresholdFromSamples(std::vector<double> a, double quantile, double spread) {
  if (a.empty()) return NAN;
  for (double x : a)
    if (std::isnan(x)) return NAN;
  double thr;
  if (spread > 0) {
    double sq = 0;
    for (double x : a) sq += x * x;
    thr = spread * std::sqrt(sq / static_cast<double>(a.size()));
  } else {
    const size_t rank = static_cast<size_t>(std::ceil(quantile * static_cast<double>(a.size())));
    const size_t k = std::min(a.size() - 1, rank > 0 ? rank - 1 : 0);
    std::nth_element(a.begin(), a.begin() + static_cast<long>(k), a.end());
    thr = a[k];
  }
  return thr > 0 ? thr : NAN;
}

CollisionFreeRuns RunCollisionFree(const RunView& run, long block_rows) {
  const Scenario& s = run.scenario;
  const DetectionConfig& d = SectionOf<DetectionConfig>(s);
  const CollisionPlan plan = PlanOf(s);
  const size_t obs = s.observers.size();
  const int n = s.n;
  const long from = std::max<long>(1, std::lround(s.metrics_from / s.timestep));
  CollisionFreeRuns out;
  out.block_rows = std::max(1L, block_rows);
  out.threshold.assign(obs, std::vector<double>(n, NAN));
  out.block_score.assign(obs, {});
  out.alarm_onsets.assign(obs, 0);
  const bool fixed = d.threshold.size() == n;
  if (fixed) {
    for (auto& t : out.threshold)
      for (int j = 0; j < n; ++j) t[j] = d.threshold[j];
  } else {
    std::vector<std::vector<std::vector<double>>> samples;
    for (int c = 0; c < plan.calibration_runs; ++c) {
      const Scenario cs =
          CollisionFree(s, plan.calibration_duration, CollisionFreeSeed(s.seed, 1, c));
      out.calibration_seeds.push_back(cs.seed);
      PreparedRun p = PrepareCollisionFree(cs);
      CalibrationSamples acc(p.record_layout, from, cs.steps, &samples);
      ExecuteOptions o;
      o.keep_record = false;
      o.accumulators = {&acc};
      ExecuteRun(p, o);
      out.calibration_s += static_cast<double>(std::max(0L, cs.steps - from)) * s.timestep;
    }
    for (size_t i = 0; i < obs; ++i)
      for (int j = 0; j < n; ++j)
        out.threshold[i][j] =
            ThresholdFromSamples(std::move(samples[i][j]), d.quantile, plan.spread);
  }
  for (int c = 0; c < plan.test_runs; ++c) {
    const Scenario ts = CollisionFree(s, plan.test_duration, CollisionFreeSeed(s.seed, 2, c));
    out.test_seeds.push_back(ts.seed);
    PreparedRun p = PrepareCollisionFree(ts);
    const long scored = std::max(0L, ts.steps - from);
    for (auto& b : out.block_score)
      b.reserve(b.size() + static_cast<size_t>(scored / out.block_rows));
    TestBlocks acc(p.record_layout, from, out.block_rows, &out);
    ExecuteOptions o;
    o.keep_record = false;
    o.accumulators = {&acc};
    ExecuteRun(p, o);
    out.test_s += static_cast<double>(scored / out.block_rows * out.block_rows) * s.timestep;
  }
  return out;
}

}  // namespace armbench
