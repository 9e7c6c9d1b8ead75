// SPDX-License-Identifier: MIT
// The observer study's report: Table 2 of the paper (max and RMS torque-estimation error per
// joint, linear vs sliding-mode observer, improvement %), the data of Figs. 3 and 4, and the
// claims ledger T1-T4.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <sstream>

#include "core/number_text.h"
#include "studies/claims.h"
#include "studies/observer/observer_pair.h"
#include "studies/observer/observer_study.h"
#include "studies/observer/paper_values.h"
#include "studies/paper_setup.h"

namespace armbench {
using nlohmann::json;

namespace {

std::vector<double> Improvement(const std::vector<double>& lin, const std::vector<double>& sl) {
  std::vector<double> out(lin.size());
  for (size_t j = 0; j < lin.size(); ++j)
    out[j] = lin[j] > 0 ? 100.0 * (lin[j] - sl[j]) / lin[j] : 0.0;
  return out;
}

std::vector<double> FromArray(const double* a, int n) { return std::vector<double>(a, a + n); }

std::string Join(const std::vector<double>& v, const char* fmt) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : " ") + ReadableNumber(fmt, x);
  return s;
}

// Fig. 4 statistics, accumulated row by row: RMS error against the true velocity, and
// roughness, the RMS of the sample-to-sample change of that error (the estimate's own jitter,
// with the true motion taken out), over [from, rows), of the STSMO's velocity estimate and of
// the finite difference of the measured angle (0 at row 0).
class Table2Stream final : public RowAccumulator {
 public:
  Table2Stream(const Scenario& s, const RecordLayout& L, int sliding, long rows)
      : n_(L.n),
        from_(std::max(1L, std::min<long>(rows, std::lround(s.metrics_from / s.timestep)))),
        dt_(s.timestep),
        q_meas_(L.q_meas),
        qd_(L.qd),
        qd_hat_(L.qd_hat[sliding]),
        prev_q_meas_(n_, 0.0),
        prev_e_(n_, 0.0),
        prev_e_fd_(n_, 0.0),
        rms_(n_, 0.0),
        rough_(n_, 0.0),
        fd_rms_(n_, 0.0),
        fd_rough_(n_, 0.0) {}

  void Add(long k, const double* row) override {
    const bool scored = k >= from_;
    count_ += scored;
    for (int j = 0; j < n_; ++j) {
      const double e = row[qd_hat_ + j] - row[qd_ + j];
      const double fd = k == 0 ? 0.0 : (row[q_meas_ + j] - prev_q_meas_[j]) / dt_;
      const double e_fd = fd - row[qd_ + j];
      if (scored) {
        const double dv = e - prev_e_[j], dv_fd = e_fd - prev_e_fd_[j];
        rms_[j] += e * e;
        rough_[j] += dv * dv;
        fd_rms_[j] += e_fd * e_fd;
        fd_rough_[j] += dv_fd * dv_fd;
      }
      prev_e_[j] = e;
      prev_e_fd_[j] = e_fd;
      prev_q_meas_[j] = row[q_meas_ + j];
    }
  }

  // stsmo_rms_error, finite_difference_rms_error, stsmo_roughness, finite_difference_roughness.
  void Finish(std::vector<double>& v_rms, std::vector<double>& fd_rms, std::vector<double>& v_rough,
              std::vector<double>& fd_rough) const {
    auto rms = [&](const std::vector<double>& sum) {
      std::vector<double> out(n_);
      for (int j = 0; j < n_; ++j) out[j] = std::sqrt(sum[j] / std::max(1L, count_));
      return out;
    };
    v_rms = rms(rms_);
    fd_rms = rms(fd_rms_);
    v_rough = rms(rough_);
    fd_rough = rms(fd_rough_);
  }

 private:
  const int n_;
  const long from_;
  const double dt_;
  const int q_meas_, qd_, qd_hat_;
  std::vector<double> prev_q_meas_, prev_e_, prev_e_fd_;
  std::vector<double> rms_, rough_, fd_rms_, fd_rough_;
  long count_ = 0;
};

// The data behind Fig. 3 and Fig. 4, as files of the run's directory.
void FigureData(const RunView& run, long from, int sliding,
                std::map<std::string, std::string>& files) {
  const Record& r = run.record;
  const int lag = run.observer_torque_lag;
  const int n = r.layout.n;
  const double dt = run.scenario.timestep;
  const size_t n_obs = r.layout.observer_ids.size();
  // Fig. 3: histogram of tau_hat - tau per joint and observer; common bins per joint.
  {
    std::ostringstream f;  // a file of the result tree (runner/result_tree.h)
    f << "joint,observer,bin_low,bin_high,count,density\n";
    const int bins = 60;
    for (int j = 0; j < n; ++j) {
      double span = 0;
      const long k0 = std::max<long>(from, lag);
      auto err = [&](size_t i, long k) {  // aligned as in metrics.json
        return r.At(k, r.layout.tau_hat[i] + j) - r.At(k - lag, r.layout.tau + j);
      };
      for (size_t i = 0; i < n_obs; ++i)
        for (long k = k0; k < r.rows; ++k) span = std::max(span, std::fabs(err(i, k)));
      if (span == 0) span = 1;
      const double w = 2 * span / bins;
      for (size_t i = 0; i < n_obs; ++i) {
        std::vector<long> count(bins, 0);
        for (long k = k0; k < r.rows; ++k)
          count[std::clamp(static_cast<int>((err(i, k) + span) / w), 0, bins - 1)]++;
        const double total = std::max(1L, r.rows - k0);
        char line[256];
        for (int b = 0; b < bins; ++b) {
          std::snprintf(line, sizeof(line), "%d,%s,%.17g,%.17g,%ld,%.17g\n", j + 1,
                        r.layout.observer_ids[i].c_str(), -span + b * w, -span + (b + 1) * w,
                        count[b], count[b] / total / w);
          f << line;
        }
      }
    }
    files["fig3_error_histograms.csv"] = f.str();
  }
  // Fig. 4: STSMO velocity estimate against the finite difference of the measured angle.
  {
    std::ostringstream f;
    f << "t";
    for (int j = 1; j <= n; ++j) f << ",qd" << j << ",stsmo.qd_hat" << j << ",fd" << j;
    f << "\n";
    char buf[96];
    for (long k = 1; k < r.rows; ++k) {
      std::snprintf(buf, sizeof(buf), "%.17g", r.At(k, r.layout.t));
      f << buf;
      for (int j = 0; j < n; ++j) {
        const double fd = (r.At(k, r.layout.q_meas + j) - r.At(k - 1, r.layout.q_meas + j)) / dt;
        std::snprintf(buf, sizeof(buf), ",%.17g,%.17g,%.17g", r.At(k, r.layout.qd + j),
                      r.At(k, r.layout.qd_hat[sliding] + j), fd);
        f << buf;
      }
      f << "\n";
    }
    files["fig4_velocity.csv"] = f.str();
  }
}

}  // namespace

namespace {

// Table 2 compares the pair: with either of them diverged it has no numbers, and each claim's
// verdict is "diverged" (the observers' own figures, where they have any, are in
// metrics.json's observers).
json DivergedTable2(const Scenario& s, const json& metrics, int lin, int sl) {
  json t;
  t["linear"] = s.observers[lin].id;
  t["sliding"] = s.observers[sl].id;
  json diverged = json::object();
  std::string ours;
  for (const auto& o : s.observers) {
    const json& m = metrics["observers"][o.id];
    if (!m.contains("diverged_at_s")) continue;
    diverged[o.id] = m["diverged_at_s"];
    char buf[160];
    std::snprintf(buf, sizeof(buf), "%sobserver '%s' diverged at t = %.6g s",
                  ours.empty() ? "" : "; ", o.id.c_str(), m["diverged_at_s"].get<double>());
    ours += buf;
  }
  t["diverged"] = diverged;
  json claims = json::array();
  for (const char* id : {"T1", "T2", "T3", "T4"}) {
    json c = Claim(id, "Table 2 / Fig. 4 claim (not judged: an observer of the pair diverged)",
                   "see the paper", ours, false);
    c["verdict"] = "diverged";
    claims.push_back(c);
  }
  t["claims"] = claims;
  return t;
}

}  // namespace

std::string FormatDivergedTable2(const json& t) {
  std::string s = "Table 2: linear observer '" + t["linear"].get<std::string>() +
                  "' vs sliding-mode observer '" + t["sliding"].get<std::string>() +
                  "': no numbers, an observer diverged\n";
  for (const auto& [id, at] : t["diverged"].items()) {
    char buf[160];
    std::snprintf(buf, sizeof(buf), "  %s: diverged at t = %.6g s\n", id.c_str(), at.get<double>());
    s += buf;
  }
  return s + "Claims:\n" + FormatClaims(t["claims"]);
}

namespace {

// The pair's max and RMS errors with the improvement, and every other observer's own rows.
json ErrorRows(const Scenario& s, const json& metrics, int lin, int sl) {
  const json& ml = metrics["observers"][s.observers[lin].id];
  const json& ms = metrics["observers"][s.observers[sl].id];
  json t;
  t["linear"] = s.observers[lin].id;
  t["sliding"] = s.observers[sl].id;
  for (const char* stat : {"max", "rms"}) {
    const std::string key = std::string("tau_error_") + stat;
    std::vector<double> a = ml[key], b = ms[key];
    t[std::string(stat) + "_error"] = {
        {"linear", a}, {"sliding", b}, {"improvement_percent", Improvement(a, b)}};
  }
  // Every other observer of the run, for its own rows of the table.
  json others = json::object();
  for (size_t i = 0; i < s.observers.size(); ++i)
    if (static_cast<int>(i) != lin && static_cast<int>(i) != sl &&
        !metrics["observers"][s.observers[i].id].contains("diverged_at_s"))
      others[s.observers[i].id] = {
          {"max_error", metrics["observers"][s.observers[i].id]["tau_error_max"]},
          {"rms_error", metrics["observers"][s.observers[i].id]["tau_error_rms"]}};
  t["others"] = others;
  t["interval"] = "none: point estimate from one seed (run with --seeds N for intervals)";
  return t;
}

// The paper's Table 2 rows, its printed improvements and those recomputed from its rows.
json PaperTable2() {
  auto pl = FromArray(paper::kMaxLinear, 6), ps = FromArray(paper::kMaxSliding, 6);
  auto rl = FromArray(paper::kRmsLinear, 6), rs = FromArray(paper::kRmsSliding, 6);
  return {{"max_error",
           {{"linear", pl},
            {"sliding", ps},
            {"improvement_percent_printed", FromArray(paper::kMaxImprovementPrinted, 6)},
            {"improvement_percent_from_rows", Improvement(pl, ps)}}},
          {"rms_error",
           {{"linear", rl},
            {"sliding", rs},
            {"improvement_percent_printed", FromArray(paper::kRmsImprovementPrinted, 6)},
            {"improvement_percent_from_rows", Improvement(rl, rs)}}}};
}

// Fig. 4 statistics: streamed while the run stepped, or replayed from the kept record.
json VelocityStatistics(const RunView& run, int sl) {
  const Record& r = run.record;
  const Table2Stream* stream = dynamic_cast<const Table2Stream*>(run.stream);
  std::unique_ptr<Table2Stream> replay;
  if (!stream) {
    replay = std::make_unique<Table2Stream>(run.scenario, r.layout, sl, r.rows);
    for (long k = 0; k < r.rows; ++k) replay->Add(k, r.Row(k));
    stream = replay.get();
  }
  std::vector<double> v_rms, v_rough, fd_rms, fd_rough;
  stream->Finish(v_rms, fd_rms, v_rough, fd_rough);
  return {{"stsmo_rms_error", v_rms},
          {"finite_difference_rms_error", fd_rms},
          {"stsmo_roughness", v_rough},
          {"finite_difference_roughness", fd_rough}};
}

// T3: every joint's improvement within 10 points of the paper's, max and RMS.
json ImprovementClaim(const json& t) {
  std::vector<double> ours_max = t["max_error"]["improvement_percent"],
                      ours_rms = t["rms_error"]["improvement_percent"];
  std::vector<double> p_max = t["paper"]["max_error"]["improvement_percent_from_rows"],
                      p_rms = t["paper"]["rms_error"]["improvement_percent_from_rows"];
  bool within = true;
  for (int j = 0; j < 6; ++j)
    within = within && std::fabs(ours_max[j] - p_max[j]) <= 10 &&
             std::fabs(ours_rms[j] - p_rms[j]) <= 10;
  return Claim("T3",
               "per-joint improvement percentages (rule: every joint within 10 points "
               "of the paper's, max and RMS)",
               "max " + Join(p_max, "%.1f") + " / RMS " + Join(p_rms, "%.1f"),
               "max " + Join(ours_max, "%.1f") + " / RMS " + Join(ours_rms, "%.1f"), within);
}

// T4: the STSMO's velocity estimate rougher or smoother than the finite difference, per joint.
json SmootherClaim(const json& v, int n, int* smoother) {
  const std::vector<double> v_rough = v["stsmo_roughness"],
                            fd_rough = v["finite_difference_roughness"],
                            v_rms = v["stsmo_rms_error"], fd_rms = v["finite_difference_rms_error"];
  *smoother = 0;
  for (int j = 0; j < n; ++j) *smoother += v_rough[j] < fd_rough[j];
  return Claim("T4",
               "STSMO velocity estimate smoother than the finite difference (roughness = "
               "RMS of the sample-to-sample change of the estimation error)",
               "smoother (Fig. 4, joints 1 and 3)",
               "smoother on " + std::to_string(*smoother) + " of " + std::to_string(n) +
                   " joints; roughness stsmo " + Join(v_rough, "%.3g") + " vs fd " +
                   Join(fd_rough, "%.3g") + " rad/s; RMS error vs true velocity stsmo " +
                   Join(v_rms, "%.3g") + " vs fd " + Join(fd_rms, "%.3g") + " rad/s",
               *smoother == n);
}

// The claims ledger T1-T4 (T3 only on the paper's setup); the joints each claim holds on.
json Table2RunClaims(json& t, int n, bool paper_shape) {
  std::vector<double> maxl = t["max_error"]["linear"], maxs = t["max_error"]["sliding"];
  std::vector<double> rmsl = t["rms_error"]["linear"], rmss = t["rms_error"]["sliding"];
  auto count_below = [](const std::vector<double>& a, const std::vector<double>& b) {
    int c = 0;
    for (size_t j = 0; j < a.size(); ++j) c += b[j] < a[j];
    return c;
  };
  json claims = json::array();
  const int t1 = count_below(maxl, maxs), t2 = count_below(rmsl, rmss);
  claims.push_back(Claim("T1", "sliding-mode max error below linear on every joint",
                         "6 of 6 joints",
                         std::to_string(t1) + " of " + std::to_string(n) + " joints", t1 == n));
  claims.push_back(Claim("T2", "sliding-mode RMS error below linear on every joint",
                         "6 of 6 joints",
                         std::to_string(t2) + " of " + std::to_string(n) + " joints", t2 == n));
  if (paper_shape) claims.push_back(ImprovementClaim(t));
  int smoother = 0;
  claims.push_back(SmootherClaim(t["velocity"], n, &smoother));
  t["joints_holding"] = {{"T1", t1}, {"T2", t2}, {"T4", smoother}};
  return claims;
}

}  // namespace

void AnalyzeTable2Run(const RunView& run, RunAnalysis& out) {
  const Record& r = run.record;
  const json& metrics = run.metrics;
  const int lin = FindPairObserver(run.scenario, SectionOf<ObserverPair>(run.scenario).baseline),
            sl = FindPairObserver(run.scenario, SectionOf<ObserverPair>(run.scenario).proposed);
  if (lin < 0 || sl < 0 || lin == sl) return;
  const int n = r.layout.n;
  const Scenario& s = run.scenario;
  const long from = std::min<long>(r.rows, std::lround(s.metrics_from / s.timestep));
  if (metrics["observers"][s.observers[lin].id].contains("diverged_at_s") ||
      metrics["observers"][s.observers[sl].id].contains("diverged_at_s")) {
    out.metrics["table2_diverged"] = DivergedTable2(s, metrics, lin, sl);
    return;
  }
  json t = ErrorRows(s, metrics, lin, sl);
  const bool paper_shape = n == 6 && RunsModel(s, kObserverPaperModelSha256);
  if (paper_shape) t["paper"] = PaperTable2();
  t["velocity"] = VelocityStatistics(run, sl);
  const json claims = Table2RunClaims(t, n, paper_shape);
  if (paper_shape) {
    t["claims"] = claims;
  } else {
    t["claims"] = json::array();
    t["comparisons"] = AsComparisons(claims);
    t["setup"] = NotPaperSetupNote("models/er3.xml", "observers");
  }
  out.metrics["table2"] = t;
  // Figs. 3 and 4 need the series: only a run that kept its record writes their data.
  if (run.keeps_files && r.rows > 0) FigureData(run, from, sl, out.files);
}

PostRunHook Table2Hook() {
  PostRunHook hook(&AnalyzeTable2Run);
  hook.needs_record = false;  // Table 2 streams; Fig. 3/4 data come with a written series
  hook.stream = [](const PreparedRun& run) -> std::unique_ptr<RowAccumulator> {
    const int lin = FindPairObserver(run.scenario, SectionOf<ObserverPair>(run.scenario).baseline),
              sl = FindPairObserver(run.scenario, SectionOf<ObserverPair>(run.scenario).proposed);
    if (lin < 0 || sl < 0 || lin == sl) return nullptr;
    return std::make_unique<Table2Stream>(run.scenario, run.record_layout, sl, run.steps);
  };
  return hook;
}

std::string FormatObserverTable2(const json& t) {
  std::string s;
  char buf[256];
  const size_t n = t["max_error"]["linear"].size();
  const bool paper = t.contains("paper");
  s += "Table 2: torque estimation error (N m), linear observer '" +
       t["linear"].get<std::string>() + "' vs sliding-mode observer '" +
       t["sliding"].get<std::string>() + "'" + (paper ? "; [paper] beside ours" : "") + "\n";
  s += "                              ";
  for (size_t j = 0; j < n; ++j) {
    std::snprintf(buf, sizeof(buf), paper ? "   joint %zu        " : " joint %zu", j + 1);
    s += buf;
  }
  s += "\n";
  auto row = [&](const std::string& label, const json& ours, const json* theirs, bool pct) {
    std::snprintf(buf, sizeof(buf), "%-30s", label.c_str());
    s += buf;
    for (size_t j = 0; j < n; ++j) {
      const double v = ours[j].get<double>();
      if (theirs)
        s += ReadableNumber(pct ? " %7.2f%%" : " %8.4f", v) +
             ReadableNumber(pct ? " [%6.2f%%]" : " [%7.4f]", (*theirs)[j].get<double>());
      else if (paper)  // keep the columns of the rows with the paper's number
        s += ReadableNumber(" %8.4f          ", v);
      else
        s += ReadableNumber(pct ? " %7.2f%%" : " %8.4f", v);
    }
    s += "\n";
  };
  for (const char* stat : {"max", "rms"}) {
    const std::string key = std::string(stat) + "_error";
    const std::string title = std::string(stat) == "max" ? "max error" : "RMS error";
    const json* pl = paper ? &t["paper"][key]["linear"] : nullptr;
    const json* ps = paper ? &t["paper"][key]["sliding"] : nullptr;
    const json* pi = paper ? &t["paper"][key]["improvement_percent_from_rows"] : nullptr;
    row(title + "  linear", t[key]["linear"], pl, false);
    row(title + "  sliding-mode", t[key]["sliding"], ps, false);
    row(title + "  improvement", t[key]["improvement_percent"], pi, true);
    if (t.contains("others"))
      for (auto it = t["others"].begin(); it != t["others"].end(); ++it)
        row(title + "  " + it.key(), it.value()[key], nullptr, false);
    if (paper)
      row(title + "  paper printed [rows]", t["paper"][key]["improvement_percent_printed"],
          &t["paper"][key]["improvement_percent_from_rows"], true);
  }
  if (paper)
    s +=
        "Improvement = (linear - sliding) / linear, computed from the error rows. The paper prints "
        "RMS\n"
        "improvements 57.70% (joint 1) and 6.66% (joint 5); its own rows give 53.81% and 57.88%.\n";
  s +=
      "Point estimate from one seed: no interval. armbench run ... --seeds 32 gives means with 95% "
      "intervals\nand three-valued verdicts.\n";
  if (t.contains("setup")) {
    s += "\nComparisons, " + t["setup"].get<std::string>() + " (one seed):\n";
    s += FormatClaims(t["comparisons"], "comparisons");
  } else {
    s += "\nClaims ledger (observer paper; one seed):\n";
    s += FormatClaims(t["claims"]);
  }
  return s;
}

}  // namespace armbench
