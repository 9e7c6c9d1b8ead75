// SPDX-License-Identifier: MIT
// The controller paper's figures from each controller's child directory (timeseries.csv,
// metrics.json) and the parent's report.runs (bound of eq. (22)):
//   per controller, "position and synchronization errors" (e = q - q_d and E = T e, eq. (11)-(12))
//   and "input torques" (tau_cmd per joint with +-tau_max and +-bound (22)) as in the paper's
//   Fig. 1-10 (Fig. 1/3 LOPD+S, 2/4 SOFPD+S, 5/6 SOPD+, 7/8 SOPD+S, 9/10 SOFPD+);
//   one comparison of every controller (errors and torques per joint).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "core/error.h"
#include "figures/csv_table.h"
#include "figures/figures.h"
#include "figures/palette.h"
#include "figures/series.h"
#include "studies/controller/controller_study.h"

namespace armbench::figures {
namespace fs = std::filesystem;
namespace {

struct ControllerRun {
  std::string label, kind;
  CsvTable ts;
  int n = 0;
  std::vector<double> tau_max, bound;
};

// The paper's figure numbers (errors, torques) of each controller it shows.
std::pair<int, int> PaperFigures(const std::string& kind) {
  static const std::map<std::string, std::pair<int, int>> k{{"lopd_s", {1, 3}},
                                                            {"sofpd_s", {2, 4}},
                                                            {"sopd", {5, 6}},
                                                            {"sopd_s", {7, 8}},
                                                            {"sofpd", {9, 10}}};
  auto it = k.find(kind);
  return it == k.end() ? std::pair<int, int>{0, 0} : it->second;
}

std::string PaperName(const std::string& kind) {
  static const std::map<std::string, std::string> k{{"lopd_s", "LOPD+S"},
                                                    {"sofpd_s", "SOFPD+S"},
                                                    {"sopd", "SOPD+"},
                                                    {"sopd_s", "SOPD+S"},
                                                    {"sofpd", "SOFPD+"}};
  auto it = k.find(kind);
  return it == k.end() ? kind : it->second;
}

std::vector<double> Doubles(const nlohmann::json& j) {
  std::vector<double> v;
  if (j.is_array())
    for (const auto& x : j)
      if (x.is_number()) v.push_back(x.get<double>());
  return v;
}

// Seconds shown: the transient and a margin (the rest of the run is flat; final errors are in
// the tables), never more than the run.
double ShownSeconds(const nlohmann::json& runs, double duration) {
  double slowest = 0;
  for (const auto& [label, row] : runs.items())
    if (row.contains("settling_time_all") && row["settling_time_all"].is_number())
      slowest = std::max(slowest, row["settling_time_all"].get<double>());
  const double shown = slowest > 0 ? std::ceil(1.5 * slowest + 0.5) : duration;
  return std::min(duration, shown);
}

std::string Range(double t1) {
  char b[64];
  std::snprintf(b, sizeof(b), "set xrange [0:%.6g]\n", t1);
  return b;
}

std::string Secs(double t) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.3g", t);
  return b;
}

// A run's data file: per joint its position error, its synchronization error E and its
// commanded torque. has_E: E logged by the controller, else computed from e by eq. (11).
Columns RunColumns(const ControllerRun& r, bool has_E, std::vector<std::string>& header) {
  Columns cols;
  header = {"t[s]"};
  for (int j = 0; j < r.n; ++j) {
    cols.push_back(r.ts.Col("e" + JointNumber(j)));
    header.push_back("e" + JointNumber(j) + "[rad]");
  }
  for (int j = 0; j < r.n; ++j) {
    if (has_E) {
      cols.push_back(r.ts.Col("ctrl.E" + JointNumber(j)));
    } else {  // eq. (11): E_i = 2 e_i - e_(i-1) - e_(i+1), cyclic neighbours
      const auto& a = r.ts.Col("e" + JointNumber(j));
      const auto& p = r.ts.Col("e" + JointNumber((j + r.n - 1) % r.n));
      const auto& q = r.ts.Col("e" + JointNumber((j + 1) % r.n));
      std::vector<double> E(a.size());
      for (size_t k = 0; k < a.size(); ++k) E[k] = 2 * a[k] - p[k] - q[k];
      cols.push_back(E);
    }
    header.push_back("E" + JointNumber(j) + "[rad]");
  }
  for (int j = 0; j < r.n; ++j) {
    cols.push_back(r.ts.Col("tau_cmd" + JointNumber(j)));
    header.push_back("tau_cmd" + JointNumber(j) + "[Nm]");
  }
  return cols;
}

// The torque figure's plot line of joint j: its commanded torque, +-tau_max and +-bound (22).
std::string TorquePlot(const ControllerRun& r, const std::string& data, const std::string& hex,
                       int j) {
  std::string gp = "set title \"(" + std::string(1, static_cast<char>('a' + j)) + ") joint " +
                   JointNumber(j) + "\"\n";
  gp += "plot \"" + data + "\" using 1:" + std::to_string(2 + 2 * r.n + j) +
        " with lines lw 2 lc rgb \"" + hex + "\" title \"{/Symbol t}_{cmd," + JointNumber(j) +
        "}\"";
  char buf[300];
  if (j < static_cast<int>(r.tau_max.size())) {
    std::snprintf(buf, sizeof(buf),
                  ", %.10g with lines dt 2 lw 1.5 lc rgb \"%s\" title \"{/Symbol t}_{max} = %g\", "
                  "-%.10g with lines dt 2 lw 1.5 lc rgb \"%s\" notitle",
                  r.tau_max[j], kLimitColour.hex, r.tau_max[j], r.tau_max[j], kLimitColour.hex);
    gp += buf;
  }
  if (j < static_cast<int>(r.bound.size())) {
    std::snprintf(buf, sizeof(buf),
                  ", %.10g with lines dt 3 lw 1.5 lc rgb \"%s\" title \"bound (22) = %.2f\", "
                  "-%.10g with lines dt 3 lw 1.5 lc rgb \"%s\" notitle",
                  r.bound[j], kBoundColour.hex, r.bound[j], r.bound[j], kBoundColour.hex);
    gp += buf;
  }
  return gp + "\n";
}

// The errors figure: position errors above, synchronization errors below.
std::string ErrorsScript(const ControllerRun& r, double shown, const std::string& data,
                         const std::string& title, const std::string& hex) {
  std::string gp = "set multiplot layout 2,1 title " + GpLabel(title) + " textcolor rgb \"" + hex +
                   "\"\nset xlabel \"t [s]\"\n" + Range(shown) +
                   "set key outside right top font \",9\"\n";  // never over a curve
  for (int panel = 0; panel < 2; ++panel) {
    gp += panel == 0 ? "set ylabel \"position error e_i = q_i - q_{d,i} [rad]\"\nset title "
                       "\"position errors\"\n"
                     : "set ylabel \"synchronization error E_i [rad]\"\nset title "
                       "\"synchronization errors E = T e (eq. 11-12)\"\n";
    gp += "plot ";
    for (int j = 0; j < r.n; ++j)
      gp += std::string(j ? ", " : "") + "\"" + data +
            "\" using 1:" + std::to_string(2 + panel * r.n + j) + " with lines lw 2 dt " +
            std::to_string(j + 1) + " lc rgb \"" + JointColour(j).hex + "\" title \"joint " +
            JointNumber(j) + "\"";
    gp += "\n";
  }
  return gp;
}

void AddRunFigures(const ControllerRun& r, double shown, const FigureOptions& o, FigureSet& set,
                   const std::string& scenario) {
  const auto& t = r.ts.Col("t");
  const size_t end = RowAt(t, shown + 1e-9);
  const bool has_E = r.ts.Has("ctrl.E1");
  std::vector<std::string> header;
  const Columns cols = RunColumns(r, has_E, header);
  const std::string data = r.label + ".dat";
  set.WriteData(data, header, Envelope(t, cols, 0, end, kEnvelopeBuckets));
  const auto [fe, ft] = PaperFigures(r.kind);
  const std::string name = PaperName(r.kind), hex = ColourOf(r.kind).hex;
  const std::string cf_e = fe ? " (paper Fig. " + std::to_string(fe) + ")" : "";
  const std::string cf_t = ft ? " (paper Fig. " + std::to_string(ft) + ")" : "";
  // Errors: two panels.
  set.Add(
      {r.label + "_errors",
       name + ": position and synchronization errors" + cf_e,
       "Position errors e = q - q_d and synchronization errors E = T e (eq. 11-12; " +
           std::string(has_E ? "logged by the controller" : "computed from e") + ") of " + name +
           ", first " + Secs(shown) + " s. One seed, deterministic plant: a point estimate.",
       {data}},
      ErrorsScript(
          r, shown, data,
          scenario + " / " + r.label + ": position and synchronization errors of " + name + cf_e,
          hex),
      o.width, 700);
  // Torques: one panel per joint, with +-tau_max and +-bound (22).
  std::string gp = "set multiplot layout " + std::to_string(r.n) + ",1 title " +
                   GpLabel(scenario + " / " + r.label + ": input torques of " + name + cf_t) +
                   " textcolor rgb \"" + hex +
                   "\"\nset xlabel \"t [s]\"\nset ylabel \"{/Symbol t}_{cmd} [N m]\"\n" +
                   Range(shown) +
                   "set key outside right font \",9\"\n"
                   // Headroom above and below: a limit line at the autoscaled range's end hid in
                   // the frame.
                   "set offsets 0, 0, graph 0.06, graph 0.06\n";
  for (int j = 0; j < r.n; ++j) gp += TorquePlot(r, data, hex, j);
  set.Add({r.label + "_torques",
           name + ": input torques" + cf_t,
           "Commanded torque per joint of " + name +
               " (before any clamping), with +-tau_max (dashed red) and, for the saturated laws, "
               "+-the a-priori bound of eq. (22) (dotted grey). First " +
               Secs(shown) + " s. One seed: a point estimate.",
           {data}},
          gp, o.width, 240 * r.n + 60);
}

void AddComparison(const std::vector<ControllerRun>& runs, double shown, const FigureOptions& o,
                   FigureSet& set, const std::string& scenario) {
  const int n = runs.front().n;
  // One key for all panels, in two rows above them (controllers, then tau_max), so no key
  // covers a curve: the panels span 7 %..86 % of the height.
  std::string gp = "set multiplot layout " + std::to_string(n) +
                   ",2 margins 0.08,0.98,0.06,0.86 spacing 0.09,0.09 title " +
                   GpLabel(scenario + ": every controller, position errors and input torques") +
                   "\nset xlabel \"t [s]\"\n" + Range(shown) +
                   "set key horizontal maxcols 8 width 1 center top noopaque nobox font \",10\"\n";
  std::vector<std::string> data;
  for (const auto& r : runs) data.push_back(r.label + ".dat");
  for (int j = 0; j < n; ++j) {
    for (int panel = 0; panel < 2; ++panel) {
      gp += panel == 0
                ? "set ylabel \"e_" + JointNumber(j) + " [rad]\"\nset title \"joint " +
                      JointNumber(j) + ": position error\"\n"
                : "set ylabel \"{/Symbol t}_{cmd," + JointNumber(j) +
                      "} [N m]\"\nset title \"joint " + JointNumber(j) + ": input torque\"\n";
      // Only the bottom row names the time axis: no label runs into the title under it.
      gp += j == n - 1 ? "set xlabel \"t [s]\"\n" : "unset xlabel\n";
      // Torques: headroom so a tau_max line at the range's end does not hide in the frame.
      gp += panel == 1 ? "set offsets 0, 0, graph 0.06, graph 0.06\n" : "set offsets 0, 0, 0, 0\n";
      if (j == 0)  // the first row's keys: controllers in row 1, tau_max in row 2
        gp += panel == 0 ? "set key at screen 0.5, screen 0.955\n"
                         : "set key at screen 0.5, screen 0.915\n";
      gp += "plot ";
      for (size_t i = 0; i < runs.size(); ++i) {
        const int col = panel == 0 ? 2 + j : 2 + 2 * n + j;
        gp += std::string(i ? ", " : "") + "\"" + data[i] + "\" using 1:" + std::to_string(col) +
              " with lines lw 2 lc rgb \"" + ColourOf(runs[i].kind).hex + "\" " +
              (j == 0 && panel == 0 ? "title " + GpLabel(PaperName(runs[i].kind)) : "notitle");
      }
      if (panel == 1 && j < static_cast<int>(runs.front().tau_max.size())) {
        char buf[200];
        const double m = runs.front().tau_max[j];
        std::snprintf(buf, sizeof(buf),
                      ", %.10g with lines dt 2 lc rgb \"%s\" %s, -%.10g "
                      "with lines dt 2 lc rgb \"%s\" notitle",
                      m, kLimitColour.hex, j == 0 ? "title \"{/Symbol t}_{max}\"" : "notitle", m,
                      kLimitColour.hex);
        gp += buf;
      }
      gp += "\n";
    }
  }
  set.Add({"comparison", "Every controller compared",
           "Position error (left) and commanded torque (right) per joint of every controller of "
           "this scenario, tau_max dashed red. First " +
               Secs(shown) + " s. One seed: a point estimate.",
           data},
          gp, o.width, 260 * n + 60);
}

}  // namespace

void AddControllerFigures(const std::string& dir, const FigureOptions& o, FigureSet& set) {
  const nlohmann::json metrics = ReadJson((fs::path(dir) / "metrics.json").string());
  const nlohmann::json& runs = metrics["report"]["runs"];
  if (!runs.is_object() || runs.empty()) return;
  const std::string scenario = metrics.value("name", fs::path(dir).filename().string());
  std::vector<ControllerRun> loaded;
  double duration = 0;
  for (const auto& [label, row] : runs.items()) {
    const fs::path child = fs::path(dir) / label;
    if (!fs::exists(child / "timeseries.csv")) continue;  // a failed run or no series written
    ControllerRun r;
    r.label = label;
    r.kind = row.value("controller", label);
    r.ts = CsvTable::Read((child / "timeseries.csv").string());
    while (r.ts.Has("e" + JointNumber(r.n)) && r.ts.Has("tau_cmd" + JointNumber(r.n))) ++r.n;
    if (r.n == 0) continue;
    const nlohmann::json cm = ReadJson((child / "metrics.json").string());
    if (cm.contains("torque")) r.tau_max = Doubles(cm["torque"].value("tau_max", nlohmann::json()));
    r.bound = Doubles(row.value("bound_eq22", nlohmann::json()));
    duration = std::max(duration, r.ts.Col("t").back());
    loaded.push_back(std::move(r));
  }
  if (loaded.empty()) return;
  // The paper's order (its figure numbers), then any other controller.
  std::stable_sort(loaded.begin(), loaded.end(),
                   [](const ControllerRun& a, const ControllerRun& b) {
                     const int fa = PaperFigures(a.kind).first, fb = PaperFigures(b.kind).first;
                     return (fa ? fa : 99) < (fb ? fb : 99);
                   });
  const double shown = ShownSeconds(runs, duration);
  for (const auto& r : loaded) AddRunFigures(r, shown, o, set, scenario);
  if (loaded.size() > 1) AddComparison(loaded, shown, o, set, scenario);
}

}  // namespace armbench::figures
