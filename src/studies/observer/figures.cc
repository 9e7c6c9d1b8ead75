// SPDX-License-Identifier: MIT
// The observer paper's figures from an observer run's timeseries.csv:
//   Fig. 2 true torque and each observer's estimate per joint (whole run, and a zoom window);
//   Fig. 3 distribution of the estimation error per joint and observer (density);
//   Fig. 4 true velocity, STSMO estimate, raw and low-passed finite difference.
// Errors are aligned exactly as in metrics.json (runner/metrics.h): the estimate at row k
// against the torque applied over [t_(k-1), t_k], i.e. tau of row k - 1, over t >= metrics.from.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "figures/csv_table.h"
#include "figures/figures.h"
#include "figures/palette.h"
#include "figures/series.h"
#include "studies/observer/observer_study.h"

namespace armbench::figures {
namespace fs = std::filesystem;
namespace {

constexpr int kMaxBins = 600;  // Freedman-Diaconis bins per joint at most (a panel is ~550 px)

struct ObserverRun {
  CsvTable ts;
  int n = 0;
  size_t k0 = 1;  // first scored row
  double dt = 0.001;
  std::vector<std::string> ids, kinds;
  double velocity_cutoff_hz = 50;
};

ObserverRun Load(const std::string& dir) {
  ObserverRun r;
  const nlohmann::json sc = ReadJson((fs::path(dir) / "scenario.json").string());
  r.ts = CsvTable::Read((fs::path(dir) / "timeseries.csv").string());
  for (const auto& o : sc.value("observers", nlohmann::json::array())) {
    r.ids.push_back(o.value("id", o.value("kind", "")));
    r.kinds.push_back(o.value("kind", ""));
    if (o.value("kind", "") == "momentum" && o.contains("velocity_cutoff_hz"))
      r.velocity_cutoff_hz = o["velocity_cutoff_hz"].get<double>();
  }
  while (r.ts.Has("tau" + JointNumber(r.n))) ++r.n;
  const nlohmann::json log = sc.value("log", nlohmann::json::object());
  const int every = log.value("every", 1);
  if (every != 1)
    throw InputError((fs::path(dir) / "scenario.json").string(), "log.every",
                     "the observer figures need every step logged (log.every = 1)");
  r.dt = sc.value("timestep", 0.001);  // the sample period of q_meas (fig4_velocity.csv too)
  const double from = sc.value("metrics", nlohmann::json::object()).value("from", 0.0);
  r.k0 = std::max<size_t>(1, static_cast<size_t>(std::lround(from / sc.value("timestep", 0.001))));
  return r;
}

// tau of row k-1 at row k (row 0: its own), the torque the estimate at row k can reveal.
std::vector<double> LaggedTorque(const ObserverRun& r, int j) {
  const auto& tau = r.ts.Col("tau" + JointNumber(j));
  std::vector<double> lag(tau.size());
  for (size_t k = 0; k < tau.size(); ++k) lag[k] = tau[k ? k - 1 : 0];
  return lag;
}

std::string Layout(int n) {
  return std::to_string((n + 1) / 2) + "," + std::to_string(n > 1 ? 2 : 1);
}

struct Window {
  double from, to;
};

Window ZoomWindow(const ObserverRun& r, const FigureOptions& o, double default_length) {
  const auto& t = r.ts.Col("t");
  const double end = t.empty() ? 0 : t.back();
  if (!std::isnan(o.zoom_from) && !std::isnan(o.zoom_to)) return {o.zoom_from, o.zoom_to};
  const double mid = end / 2;
  return {mid, std::min(end, mid + default_length)};
}

// Fig. 2: for each joint, tau (black) and each observer's tau_hat, columns in the data file:
// t, then per joint: tau, tau_hat of each observer.
void AddFig2(const ObserverRun& r, const FigureOptions& o, FigureSet& set, bool zoom) {
  const auto& t = r.ts.Col("t");
  Columns cols;
  std::vector<std::string> header{"t[s]"};
  for (int j = 0; j < r.n; ++j) {
    cols.push_back(LaggedTorque(r, j));
    header.push_back("tau" + JointNumber(j));
    for (const auto& id : r.ids) {
      cols.push_back(r.ts.Col(id + ".tau_hat" + JointNumber(j)));
      header.push_back(id + ".tau_hat" + JointNumber(j));
    }
  }
  const Window w = zoom ? ZoomWindow(r, o, 1.0) : Window{t.front(), t.back()};
  const size_t b = RowAt(t, w.from), e = RowAt(t, w.to + 1e-9);
  const std::string stem = zoom ? "fig2_torque_zoom" : "fig2_torque";
  set.WriteData(stem + ".dat", header, Envelope(t, cols, b, e, zoom ? 100000 : kEnvelopeBuckets));
  const int per = 1 + static_cast<int>(r.ids.size());
  // Panels between 8 % and 90 % of the height: the title and the one key above them.
  std::string gp =
      "set multiplot layout " + Layout(r.n) +
      " margins 0.06,0.98,0.07,0.9 spacing 0.07,0.11 title " +
      GpLabel(std::string("Fig. 2 joint torque and its estimates") + (zoom ? " (zoom)" : "")) +
      "\nset xlabel \"t [s]\"\nset ylabel \"torque [N m]\"\nset key top right font \",9\"\n";
  char range[96];
  std::snprintf(range, sizeof(range), "set xrange [%.6g:%.6g]\n", w.from, w.to);
  gp += range;
  gp += "set key horizontal width 2 at screen 0.5, screen 0.955 center top noopaque nobox\n";
  // Per joint the roughest estimate (a sliding-mode observer's chatter band) is drawn first and
  // the smoothest last, so no band hides a smoother estimate; the truth is drawn on top.
  const auto roughness = [&](size_t i, int j) {
    const auto& x = r.ts.Col(r.ids[i] + ".tau_hat" + JointNumber(j));
    double sum = 0;
    for (size_t k = std::max<size_t>(b, 1); k < e; ++k) sum += std::fabs(x[k] - x[k - 1]);
    return sum;
  };
  for (int j = 0; j < r.n; ++j) {
    gp += "set title \"joint " + JointNumber(j) + "\"\n";
    const int base = 2 + j * per;
    std::vector<size_t> order(r.ids.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::vector<double> rough(order.size());
    for (size_t i = 0; i < order.size(); ++i) rough[i] = roughness(i, j);
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t c) { return rough[a] > rough[c]; });
    gp += "plot ";
    for (size_t n = 0; n < order.size(); ++n) {
      const size_t i = order[n];
      gp += std::string(n ? ", " : "") + "\"" + stem +
            ".dat\" using 1:" + std::to_string(base + 1 + static_cast<int>(i)) +
            " with lines lw 1 lc rgb \"" + ColourOf(r.kinds[i]).hex + "\" title " +
            (j ? "\"\"" : GpLabel(r.ids[i]));
    }
    gp += ", \"\" using 1:" + std::to_string(base) + " with lines lw 1.5 lc rgb \"" +
          ColourOf("truth").hex + "\" title " + (j ? "\"\"" : "\"true {/Symbol t}\"") + "\n";
  }
  char cap[600];
  std::snprintf(
      cap, sizeof(cap),
      "True joint torque (black: applied over the previous 1 ms, the torque each estimate "
      "is scored against) and each observer's estimate, %s, the roughest drawn first so "
      "its band hides no smoother estimate. %s One seed: a point estimate.",
      zoom ? "zoom window" : "whole run",
      zoom ? "Every sample drawn."
           : "Drawn as a min/max envelope per ~13 ms (chatter shows as a band).");
  set.Add({stem,
           std::string("Fig. 2: joint torque and estimates") + (zoom ? " (zoom)" : ""),
           cap,
           {stem + ".dat"}},
          gp, o.width, 260 * ((r.n + 1) / 2) + 60);
}

// Joint j's estimation errors per observer over t >= metrics.from, their range and the
// Freedman-Diaconis width of the narrowest observer's errors.
struct JointErrors {
  std::vector<std::vector<double>> err;  // per observer
  std::vector<double> pooled;
  double lo = INFINITY, hi = -INFINITY, width = INFINITY;
};

JointErrors ErrorsOfJoint(const ObserverRun& r, int j) {
  const auto tau = LaggedTorque(r, j);
  JointErrors e;
  e.err.resize(r.ids.size());
  for (size_t i = 0; i < r.ids.size(); ++i) {
    const auto& th = r.ts.Col(r.ids[i] + ".tau_hat" + JointNumber(j));
    for (size_t k = r.k0; k < th.size(); ++k) e.err[i].push_back(th[k] - tau[k]);
    if (e.err[i].empty()) continue;
    const auto [mn, mx] = std::minmax_element(e.err[i].begin(), e.err[i].end());
    e.lo = std::min(e.lo, *mn);
    e.hi = std::max(e.hi, *mx);
    const double fd = FreedmanDiaconisWidth(e.err[i]);
    if (fd > 0) e.width = std::min(e.width, fd);
    e.pooled.insert(e.pooled.end(), e.err[i].begin(), e.err[i].end());
  }
  return e;
}

// Joint j's histogram rows (under- and overflow rows first and last) appended to cols; returns
// the number of bins and sets their range [*b0, *b1] and width *w.
int AddHistogramRows(const JointErrors& e, int j, const FigureOptions& o, size_t observers,
                     Columns& cols, double* b0_out, double* b1_out, double* w_out) {
  // Bins of the Freedman-Diaconis width (of the narrowest observer's errors) over the central
  // 99 % of all errors; the tails are counted in an under- and an overflow row (density NaN,
  // not drawn), so every sample is in exactly one row.
  const double lo = e.lo, hi = e.hi, width = e.width;
  const double c0 = Quantile(e.pooled, 0.005), c1 = Quantile(e.pooled, 0.995);
  double b0 = c0 - 0.05 * (c1 - c0), b1 = c1 + 0.05 * (c1 - c0);
  b0 = std::max(b0, lo);
  b1 = std::min(b1, hi);
  if (!(b1 > b0)) {
    b0 = lo - 0.5;
    b1 = hi + 0.5;
  }
  int bins = o.bins > 0
                 ? o.bins
                 : (std::isfinite(width) ? static_cast<int>(std::ceil((b1 - b0) / width)) : 60);
  bins = std::clamp(bins, 1, o.bins > 0 ? 100000 : kMaxBins);
  const double w = (b1 - b0) / bins;
  cols[0].push_back(j + 1);  // underflow row
  cols[1].push_back(lo);
  cols[2].push_back(b0);
  for (int b = 0; b < bins; ++b) {
    cols[0].push_back(j + 1);
    cols[1].push_back(b0 + b * w);
    cols[2].push_back(b + 1 == bins ? b1 : b0 + (b + 1) * w);
  }
  cols[0].push_back(j + 1);  // overflow row
  cols[1].push_back(b1);
  cols[2].push_back(hi);
  for (size_t i = 0; i < observers; ++i) {
    std::vector<double> count(bins + 2, 0);
    for (double x : e.err[i]) {
      const int b = x < b0   ? 0
                    : x > b1 ? bins + 1
                             : 1 + std::clamp(static_cast<int>((x - b0) / w), 0, bins - 1);
      count[b] += 1;
    }
    const double total = std::max<size_t>(1, e.err[i].size());
    for (int b = 0; b < bins + 2; ++b) {
      cols[3 + 2 * i].push_back(count[b]);
      cols[4 + 2 * i].push_back(b == 0 || b == bins + 1 ? NAN : count[b] / total / w);
    }
  }
  *b0_out = b0, *b1_out = b1, *w_out = w;
  return bins;
}

// Fig. 3: density of tau_hat - tau per joint and observer, common bins per joint.
void AddFig3(const ObserverRun& r, const FigureOptions& o, FigureSet& set) {
  Columns cols(3 + 2 * r.ids.size());
  std::vector<std::string> header{"joint", "bin_low[Nm]", "bin_high[Nm]"};
  for (const auto& id : r.ids) {
    header.push_back(id + ".count");
    header.push_back(id + ".density[1/Nm]");
  }
  std::string gp = "set multiplot layout " + Layout(r.n) +
                   " title \"Fig. 3 distribution of the torque estimation error\"\n"
                   "set xlabel \"estimation error (estimate - true torque) [N m]\"\n"
                   "set ylabel \"density [1/(N m)]\"\nset key top right font \",9\"\n";
  if (o.log_density) gp += "set logscale y\n";
  std::string bins_used;
  for (int j = 0; j < r.n; ++j) {
    double b0 = 0, b1 = 0, w = 0;
    const int bins = AddHistogramRows(ErrorsOfJoint(r, j), j, o, r.ids.size(), cols, &b0, &b1, &w);
    char buf[200];
    std::snprintf(buf, sizeof(buf),
                  "set title \"joint %d (%d bins of %.3g N m)\"\nset xrange [%.6g:%.6g]\n", j + 1,
                  bins, w, b0, b1);
    gp += buf;
    bins_used += (j ? ", " : "") + std::to_string(bins);
    gp += "plot ";
    for (size_t i = 0; i < r.ids.size(); ++i)
      gp += std::string(i ? ", " : "") + "\"fig3_error_histograms.dat\" index " +
            std::to_string(j) + " using (($2+$3)/2):" + std::to_string(5 + 2 * i) +
            " with histeps lw 2 lc rgb \"" + ColourOf(r.kinds[i]).hex + "\" title " +
            GpLabel(r.ids[i]);
    gp += "\n";
  }
  set.WriteData("fig3_error_histograms.dat", header, cols, /*block_column=*/0);
  const std::string how = o.bins > 0 ? "set by the user (--bins)"
                                     : "Freedman-Diaconis width of the narrowest observer's errors";
  set.Add(
      {"fig3_error_histograms",
       "Fig. 3: torque estimation error distributions",
       "Density of the estimation error per joint, common bins per joint (" + how +
           "; bins per joint: " + bins_used +
           "), over t >= metrics.from. The bins span the central 99 % of all errors (+-5 %); the "
           "tails are counted in each joint's first and last row of fig3_error_histograms.dat "
           "(density NaN, not drawn). One seed: a point estimate.",
       {"fig3_error_histograms.dat"}},
      gp, o.width, 260 * ((r.n + 1) / 2) + 60);
}

// Fig. 4: velocities of joints 1 and 3 (the paper's choice; every joint in the data file).
void AddFig4(const ObserverRun& r, const FigureOptions& o, FigureSet& set) {
  int sliding = -1;
  for (size_t i = 0; i < r.kinds.size(); ++i)
    if (r.kinds[i] == "stsmo") sliding = static_cast<int>(i);
  if (sliding < 0) return;
  const auto& t = r.ts.Col("t");
  Columns cols;
  std::vector<std::string> header{"t[s]"};
  // Low-pass of the finite difference as the momentum observer and PD+ controller compute it
  // (math/filtered_difference.h): v_k = v_(k-1) + beta ((q_k - q_(k-1))/dt - v_(k-1)).
  const double wc = 2 * M_PI * r.velocity_cutoff_hz;
  const double beta = r.dt * wc / (1 + r.dt * wc);
  for (int j = 0; j < r.n; ++j) {
    const auto& q = r.ts.Col("q_meas" + JointNumber(j));
    std::vector<double> raw(q.size(), 0), filt(q.size(), 0);
    for (size_t k = 1; k < q.size(); ++k) {
      raw[k] = (q[k] - q[k - 1]) / r.dt;
      filt[k] = filt[k - 1] + beta * (raw[k] - filt[k - 1]);
    }
    cols.push_back(r.ts.Col("qd" + JointNumber(j)));
    cols.push_back(r.ts.Col(r.ids[sliding] + ".qd_hat" + JointNumber(j)));
    cols.push_back(raw);
    cols.push_back(filt);
    for (const char* h : {"qd", ".qd_hat", "fd_raw", "fd_filtered"})
      header.push_back((h[0] == '.' ? r.ids[sliding] : "") + std::string(h) + JointNumber(j));
  }
  const Window w = ZoomWindow(r, o, 0.2);
  const size_t b = RowAt(t, w.from), e = RowAt(t, w.to + 1e-9);
  set.WriteData("fig4_velocity_zoom.dat", header, Envelope(t, cols, b, e, 100000));
  std::vector<int> joints{0};
  if (r.n >= 3) joints.push_back(2);
  std::string gp =
      "set multiplot layout " + std::to_string(joints.size()) +
      ",1 title \"Fig. 4 joint velocity estimates (zoom)\"\n"
      "set xlabel \"t [s]\"\nset ylabel \"velocity [rad/s]\"\nset key outside right font \",9\"\n";
  char buf[96];
  std::snprintf(buf, sizeof(buf), "set xrange [%.6g:%.6g]\n", w.from, w.to);
  gp += buf;
  for (int j : joints) {
    const int c = 2 + 4 * j;
    gp += "set title \"joint " + JointNumber(j) + "\"\n";
    gp += "plot \"fig4_velocity_zoom.dat\" using 1:" + std::to_string(c + 2) +
          " with lines lw 1 lc rgb \"" + ColourOf("fd_raw").hex +
          "\" title \"finite difference\", " + "\"\" using 1:" + std::to_string(c + 3) +
          " with lines lw 2 lc rgb \"" + ColourOf("fd_filtered").hex + "\" title " +
          GpLabel("low-passed FD (" + std::to_string(static_cast<int>(r.velocity_cutoff_hz)) +
                  " Hz)") +
          ", \"\" using 1:" + std::to_string(c + 1) + " with lines lw 2 lc rgb \"" +
          ColourOf("stsmo").hex + "\" title " + GpLabel(r.ids[sliding] + " estimate") +
          ", \"\" using 1:" + std::to_string(c) + " with lines lw 2 dt 2 lc rgb \"" +
          ColourOf("truth").hex + "\" title \"true velocity\"\n";
  }
  set.Add({"fig4_velocity_zoom",
           "Fig. 4: joint velocity estimates (zoom)",
           "True velocity, the STSMO's estimate, the raw finite difference (q_meas(k) - "
           "q_meas(k-1)) / dt of the measured angle, and that difference through the first-order "
           "low-pass the momentum observer and the PD+ controller use, in a window where every "
           "sample is drawn; joints 1 and 3 as in the paper, every joint in the data file. One "
           "seed: a point estimate.",
           {"fig4_velocity_zoom.dat"}},
          gp, o.width, 330 * static_cast<int>(joints.size()) + 60);
}

}  // namespace

void AddObserverFigures(const std::string& dir, const FigureOptions& o, FigureSet& set) {
  const ObserverRun r = Load(dir);
  if (r.n == 0 || r.ids.empty()) return;
  AddFig2(r, o, set, /*zoom=*/false);
  AddFig2(r, o, set, /*zoom=*/true);
  AddFig3(r, o, set);
  AddFig4(r, o, set);
}

}  // namespace armbench::figures
