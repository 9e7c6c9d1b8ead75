// SPDX-License-Identifier: MIT
// Sweeps: the regime map (for each claim, its verdict in every cell of the first two sweep
// axes, with "k of n" joints where summary.csv has the count). Ensembles: each run's statistics
// (metrics.json runs.*.figures: a numeric "mean" and an interval, "interval"/"ci"/"ci95": [lo,
// hi] or "lo"/"hi"), one panel per metric, dots at the means with interval bars, every run (sweep
// cell or variant) side by side, one figure per joint where one would hold too many dots;
// nothing is drawn when there is none.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "figures/csv_table.h"
#include "figures/figures.h"
#include "figures/palette.h"
#include "figures/series.h"

namespace armbench::figures {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> AxisOrder(const nlohmann::json& scenario, const std::string& axis) {
  std::vector<std::string> labels;
  for (const auto& a : scenario["sweep"]["axes"]) {
    if (a.value("name", "") != axis) continue;
    if (a.contains("labels"))
      for (const auto& l : a["labels"]) labels.push_back(l.get<std::string>());
  }
  return labels;
}

std::string Esc(const std::string& s) { return GpLabel(s); }

// An axis's label: its name and what it sets ("noise_std (sensors.position.noise_std)"), so the
// values on the axis can be looked up in the scenario with their unit.
std::string AxisLabel(const nlohmann::json& scenario, const std::string& axis) {
  std::string paths;
  for (const auto& a : scenario["sweep"]["axes"])
    if (a.value("name", "") == axis)
      for (const auto& p : a.value("paths", nlohmann::json::array()))
        if (p.is_string()) paths += (paths.empty() ? "" : ", ") + p.get<std::string>();
  return paths.empty() || paths == axis ? axis : axis + " (sets " + paths + ")";
}
// Tic labels are format strings in gnuplot: a literal % must be %%.
std::string TicLabel(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '%' ? std::string("%%") : std::string(1, c);
  return GpLabel(o);
}

// One ensemble statistic of one run: its mean and interval, for one series (an observer, or the
// run itself) and one joint (0 when the metric is not per joint).
struct Stat {
  std::string run, series, metric;
  int joint;
  double mean, lo, hi;
};

bool IntervalOf(const nlohmann::json& o, double* lo, double* hi) {
  for (const char* k : {"interval", "ci", "ci95"})
    if (o.contains(k) && o[k].is_array() && o[k].size() == 2 && o[k][0].is_number() &&
        o[k][1].is_number()) {
      *lo = o[k][0].get<double>();
      *hi = o[k][1].get<double>();
      return true;
    }
  for (auto [l, h] : {std::pair{"lo", "hi"}, std::pair{"low", "high"}})
    if (o.contains(l) && o.contains(h) && o[l].is_number() && o[h].is_number()) {
      *lo = o[l].get<double>();
      *hi = o[h].get<double>();
      return true;
    }
  return false;
}

// The statistics of one run's "figures" summary (keys like "observers.stsmo.tau_error_rms[2]" or
// "setpoint.iae[0]"): "observers.<id>." makes <id> the series and "observers.*.<rest>" the
// metric (the form metrics.json's units use), a trailing [j] the joint. Not a metric: the time
// scoring starts (metrics_from). A study's restatements of these (its paper's table) stay out
// of the figure because the study declares its headline metrics (StudyInfo::headline).
void CollectRun(const nlohmann::json& figures, const std::string& run, std::vector<Stat>& out) {
  if (!figures.is_object()) return;
  for (const auto& [key, v] : figures.items()) {
    double lo = 0, hi = 0;
    // Bit-identical replicates ("identical": one run repeated) have no interval: a bar at the
    // value with no error bar (NaN), never a zero-width "interval".
    const bool identical = v.is_object() && v.value("identical", false);
    if (!v.is_object() || !v.contains("mean") || !v["mean"].is_number() ||
        (!identical && !IntervalOf(v, &lo, &hi)))
      continue;
    if (identical) lo = hi = NAN;
    std::string metric = key;
    int joint = 0;
    const size_t bracket = metric.find('[');
    if (bracket != std::string::npos) {
      joint = std::atoi(metric.c_str() + bracket + 1);
      metric.resize(bracket);
    }
    if (metric == "metrics_from") continue;
    std::string series = run;
    if (metric.rfind("observers.", 0) == 0) {
      const size_t dot = metric.find('.', 10);
      if (dot == std::string::npos) continue;
      series = metric.substr(10, dot - 10);
      metric = "observers.*" + metric.substr(dot);
    }
    out.push_back({run, series, metric, joint, v["mean"].get<double>(), lo, hi});
  }
}

// Text for inside a gnuplot enhanced-text string literal (GpLabel without its quotes).
std::string Unquoted(const std::string& s) {
  const std::string q = GpLabel(s);
  return q.substr(1, q.size() - 2);
}

// A sweep cell's label "noise_std=0.001_mismatch=0.05" as its values, one per line
// ("0.001\n0.05"), and its axis names ("noise_std / mismatch"); any other label as itself.
std::string CellTic(const std::string& label, std::string* axes) {
  std::string values, names;
  size_t pos = 0;
  while (pos < label.size()) {
    const size_t eq = label.find('=', pos);
    if (eq == std::string::npos) return Unquoted(label);
    size_t end = label.find('_', eq);
    // A value ends where the next "name=" begins (names may hold '_', values do not).
    while (end != std::string::npos && label.find('=', end) == std::string::npos)
      end = std::string::npos;
    const std::string name = label.substr(pos, eq - pos);
    const std::string value = label.substr(eq + 1, end == std::string::npos ? end : end - eq - 1);
    names += (names.empty() ? "" : " / ") + name;
    values += (values.empty() ? "" : "\\n") + Unquoted(value);
    pos = end == std::string::npos ? label.size() : end + 1;
  }
  if (axes) *axes = names;
  return values;
}

// The text of claim `id` in a claims ledger ("claims": [{id, claim, ...}]) anywhere inside `j`
// (a study names its ledger's key; any depth), or "".
std::string ClaimTextIn(const nlohmann::json& j, const std::string& id) {
  if (!j.is_object()) return "";
  for (const auto& [k, v] : j.items()) {
    if (k == "claims" && v.is_array()) {
      for (const auto& c : v)
        if (c.is_object() && c.value("id", "") == id && c.contains("claim") &&
            c["claim"].is_string())
          return c["claim"].get<std::string>();
    } else if (v.is_object()) {
      const std::string t = ClaimTextIn(v, id);
      if (!t.empty()) return t;
    }
  }
  return "";
}

// "T1: <claim text>" from a child's claims ledger (metrics.json runs.<child>), else the bare id.
std::string ClaimText(const nlohmann::json& metrics, const std::string& id) {
  if (metrics.contains("runs") && metrics["runs"].is_object())
    for (const auto& [label, run] : metrics["runs"].items()) {
      const std::string t = ClaimTextIn(run, id);
      if (!t.empty()) return id + ": " + t;
    }
  return id;
}

// The first two sweep axes' cell labels in sweep order (the scenario's labels, else the order
// the rows give).
std::vector<std::vector<std::string>> CellOrder(const nlohmann::json& scenario,
                                                const nlohmann::json& rows,
                                                const std::vector<std::string>& axes) {
  std::vector<std::vector<std::string>> values(2);
  for (int a = 0; a < 2; ++a) {
    values[a] = AxisOrder(scenario, axes[a]);
    if (values[a].empty())
      for (const auto& r : rows) {
        const std::string v = r["axes"].value(axes[a], "");
        if (std::find(values[a].begin(), values[a].end(), v) == values[a].end())
          values[a].push_back(v);
      }
  }
  return values;
}

// Joint counts per cell from summary.csv (<claim>_joints), when present.
std::map<std::pair<std::string, std::string>, std::vector<double>> JointCounts(
    const std::string& dir, const std::vector<std::string>& axes,
    const std::vector<std::string>& claims) {
  std::map<std::pair<std::string, std::string>, std::vector<double>> counts;
  const fs::path summary = fs::path(dir) / "summary.csv";
  if (!fs::exists(summary)) return counts;
  const CsvTable t = CsvTable::Read(summary.string());
  if (t.Has(axes[0]) && t.Has(axes[1]))
    for (size_t r = 0; r < t.rows(); ++r) {
      std::vector<double> c;
      for (const auto& id : claims)
        c.push_back(t.Has(id + "_joints") ? t.Col(id + "_joints")[r] : NAN);
      counts[{t.Text(axes[0])[r], t.Text(axes[1])[r]}] = c;
    }
  return counts;
}

// regime_map.dat's columns: the cell's two axis indices, then per claim its verdict as a number
// and the joints it holds on.
struct RegimeData {
  std::vector<std::vector<double>> cols;
  bool any_point = false;  // a cell whose replicates are identical (a point estimate)
};

RegimeData RegimeColumns(
    const nlohmann::json& rows, const std::vector<std::string>& axes,
    const std::vector<std::vector<std::string>>& values, const std::vector<std::string>& claims,
    const std::map<std::pair<std::string, std::string>, std::vector<double>>& counts) {
  RegimeData d;
  std::vector<std::vector<double>>& cols = d.cols;
  cols.resize(2 + 2 * claims.size());
  for (const auto& r : rows) {
    const std::string x = r["axes"].value(axes[0], ""), y = r["axes"].value(axes[1], "");
    cols[0].push_back(std::find(values[0].begin(), values[0].end(), x) - values[0].begin());
    cols[1].push_back(std::find(values[1].begin(), values[1].end(), y) - values[1].begin());
    for (size_t c = 0; c < claims.size(); ++c) {
      const nlohmann::json v =
          r.contains("failed") ? nlohmann::json() : r.value(claims[c], nlohmann::json());
      if (v.is_object()) {  // reproduced 1, undecided 0.5, contradicted 0; joints reproduced
        const std::string verdict = v.value("verdict", "");
        // A point estimate (the cell's replicates identical: one run) is no verdict: -0.5.
        const bool point = verdict.rfind("point estimate", 0) == 0;
        d.any_point = d.any_point || point;
        cols[2 + 2 * c].push_back(verdict == "reproduced"     ? 1
                                  : verdict == "undecided"    ? 0.5
                                  : verdict == "contradicted" ? 0
                                  : point                     ? -0.5
                                                              : NAN);
        const nlohmann::json k = v.value("counts", nlohmann::json::object());
        cols[3 + 2 * c].push_back(k.contains("reproduced") && k["reproduced"].is_number()
                                      ? k["reproduced"].get<double>()
                                      : NAN);
        continue;
      }
      cols[2 + 2 * c].push_back(v.is_boolean() ? (v.get<bool>() ? 1 : 0) : NAN);
      auto it = counts.find({x, y});
      cols[3 + 2 * c].push_back(it == counts.end() ? NAN : it->second[c]);
    }
  }
  return d;
}

// The regime map's gnuplot commands: one panel per claim, cells as coloured boxes labelled with
// the verdict in words and the joint count.
std::string RegimeScript(const nlohmann::json& metrics, const nlohmann::json& scenario,
                         const std::vector<std::string>& axes,
                         const std::vector<std::vector<std::string>>& values,
                         const std::vector<std::string>& claims, bool three_valued,
                         bool any_point) {
  const int n = scenario.value("reference", nlohmann::json::object()).contains("offset")
                    ? static_cast<int>(scenario["reference"]["offset"].size())
                    : 0;
  std::string xt = "set xtics (", yt = "set ytics (";
  for (size_t i = 0; i < values[0].size(); ++i)
    xt += (i ? ", " : "") + TicLabel(values[0][i]) + " " + std::to_string(i);
  for (size_t i = 0; i < values[1].size(); ++i)
    yt += (i ? ", " : "") + TicLabel(values[1][i]) + " " + std::to_string(i);
  std::string gp = "set multiplot layout " + std::to_string(claims.size()) +
                   ",1 title \"Where the claims hold (green: reproduced on every joint" +
                   (three_valued ? ", grey: undecided, red: contradicted" : "") +
                   (any_point ? ", blue: ONE run, replicates identical" : "") + ")\"\n" + xt +
                   ")\n" + yt + ")\nset xlabel " + Esc(AxisLabel(scenario, axes[0])) +
                   "\nset ylabel " + Esc(axes[1]) +
                   (any_point ? "\nset palette defined (-0.5 \"#C6DBEF\", 0 \"#F4A582\", 0.5 "
                                "\"#D9D9D9\", 1 \"#A6DBA0\")\nset cbrange [-0.5:1]\n"
                              : "\nset palette defined (0 \"#F4A582\", 0.5 \"#D9D9D9\", 1 "
                                "\"#A6DBA0\")\nset cbrange [0:1]\n") +
                   "unset colorbox\nunset grid\nunset key\nset xrange [-0.5:" +
                   std::to_string(values[0].size() - 0.5) +
                   "]\nset yrange [-0.5:" + std::to_string(values[1].size() - 0.5) + "]\n";
  for (size_t c = 0; c < claims.size(); ++c) {
    const std::string v = std::to_string(3 + 2 * c), k = std::to_string(4 + 2 * c);
    gp += "set title " + Esc(ClaimText(metrics, claims[c])) + "\n";
    // The verdict in words as well as in colour (colour is never the only channel), then the
    // joints it holds on; a point-estimate cell (-0.5: its replicates are bit-identical) is
    // marked as one run, with the joints on the paper's side in that one run.
    const std::string word = "($" + v + "==1 ? \"" + (three_valued ? "reproduced" : "holds") +
                             "\" : ($" + v + "==0.5 ? \"undecided\" : ($" + v +
                             "==-0.5 ? \"one run\" : \"" + (three_valued ? "contradicted" : "no") +
                             "\")))";
    // Cells as filled boxes, not `with image`: a browser smooths the SVG's embedded image
    // into gradients between cells.
    gp += "plot \"regime_map.dat\" using 1:2:(0.5):(0.5):" + v +
          " with boxxyerror fs solid 1.0 noborder lc palette notitle, \"\" using 1:2:(valid(" + k +
          ") ? sprintf(\"%s\\n%d of " + std::to_string(n) + " " +
          (three_valued ? "reproduced" : "hold") + "\", " + word + ", int($" + k + ")) : " + word +
          ") with labels notitle\n";
  }
  return gp;
}

std::string RegimeCaption(const nlohmann::json& scenario, const std::vector<std::string>& axes,
                          bool three_valued, bool any_point) {
  return "Verdict of each claim in every cell of the sweep (" + AxisLabel(scenario, axes[0]) +
         " x " + AxisLabel(scenario, axes[1]) +
         "): green where it holds on every joint, red where not, written in each cell with "
         "the number of joints on which it holds" +
         (three_valued ? std::string(" (reproduced); each cell is an ensemble of seeds and its "
                                     "verdict comes from the 95 % intervals of the paired "
                                     "differences (grey: undecided).") +
                             (any_point ? " Blue: a POINT ESTIMATE, no verdict: the cell's "
                                          "replicates are bit-identical (one run repeated, e.g. no "
                                          "sensor noise); 'one run: k of n' counts the joints on "
                                          "the paper's side in that one run, which round-off can "
                                          "move."
                                        : "")
                       : std::string(" (summary.csv). Each cell is one seed: a point estimate."));
}

}  // namespace

void AddSweepFigures(const std::string& dir, const FigureOptions& o, FigureSet& set) {
  const nlohmann::json metrics = ReadJson((fs::path(dir) / "metrics.json").string());
  const nlohmann::json scenario = ReadJson((fs::path(dir) / "scenario.json").string());
  const nlohmann::json& rows = metrics["report"]["rows"];
  if (!rows.is_array() || rows.empty() || !scenario.contains("sweep")) return;
  std::vector<std::string> axes;
  for (const auto& a : scenario["sweep"]["axes"]) axes.push_back(a.value("name", ""));
  if (axes.size() < 2) return;  // a map needs two axes
  const std::vector<std::vector<std::string>> values = CellOrder(scenario, rows, axes);
  // A claim of a row is a boolean (one seed per cell) or, for a sweep of ensembles, an object
  // with a three-valued verdict and the counts of joints reproduced / undecided / contradicted.
  std::vector<std::string> claims;
  for (const auto& [k, v] : rows[0].items())
    if (v.is_boolean() || (v.is_object() && v.contains("verdict"))) claims.push_back(k);
  const bool three_valued = !claims.empty() && rows[0][claims[0]].is_object();
  if (claims.empty()) return;
  const RegimeData data = RegimeColumns(rows, axes, values, claims, JointCounts(dir, axes, claims));
  std::vector<std::string> header{axes[0] + "_index", axes[1] + "_index"};
  for (const auto& c : claims) {
    header.push_back(c + ".holds(1/0)");
    header.push_back(c + ".joints");
  }
  set.WriteData("regime_map.dat", header, data.cols);
  set.Add({"regime_map",
           "Regime map: where each claim holds",
           RegimeCaption(scenario, axes, three_valued, data.any_point),
           {"regime_map.dat"}},
          RegimeScript(metrics, scenario, axes, values, claims, three_valued, data.any_point),
          o.width, 300 * static_cast<int>(claims.size()) + 60);
}

namespace {

// Every run's ensemble statistics (metrics.json runs.*.figures, or a single run's figures).
std::vector<Stat> CollectStats(const nlohmann::json& metrics) {
  std::vector<Stat> stats;
  if (metrics.contains("runs") && metrics["runs"].is_object()) {
    for (const auto& [run, r] : metrics["runs"].items())
      if (r.is_object() && r.contains("figures")) CollectRun(r["figures"], run, stats);
  } else if (metrics.contains("figures")) {
    CollectRun(metrics["figures"], metrics.value("name", std::string("run")), stats);
  }
  return stats;
}

size_t IndexIn(const std::vector<std::string>& v, const std::string& x) {
  return static_cast<size_t>(std::find(v.begin(), v.end(), x) - v.begin());
}

// What the ensemble figure shows and where each dot goes.
struct EnsembleLayout {
  std::vector<std::string> panels;               // one metric each
  size_t all_panels = 0;                         // before the cap
  bool from_headline = false;                    // the study's headline metrics
  std::vector<std::string> runs;                 // in axis-value order
  std::vector<std::vector<std::string>> series;  // per panel: observers ("" for the run itself)
  std::vector<int> joints;                       // per panel
  int most_joints = 1;
  bool per_joint = false;  // one figure per joint
};

// Panels: one per metric (so one unit per axis), the observers' first; a metric whose every
// interval has no width (a constant such as tau_max) says nothing about uncertainty. The
// study's headline metrics, in its order, where the result has them; else every metric that
// varies.
void ChoosePanels(const std::vector<Stat>& stats, const std::vector<std::string>& headline,
                  EnsembleLayout& l) {
  std::map<std::string, bool> varies;
  for (const Stat& st : stats) varies[st.metric] = varies[st.metric] || st.hi > st.lo;
  for (const std::string& m : headline)
    if (std::any_of(stats.begin(), stats.end(), [&](const Stat& st) { return st.metric == m; }))
      l.panels.push_back(m);
  l.from_headline = !l.panels.empty();
  for (int observers_first = 1; observers_first >= 0 && !l.from_headline; --observers_first)
    for (const Stat& st : stats)
      if (varies[st.metric] && (st.metric.rfind("observers.", 0) == 0) == (observers_first == 1) &&
          std::find(l.panels.begin(), l.panels.end(), st.metric) == l.panels.end())
        l.panels.push_back(st.metric);
  constexpr size_t kMaxPanels = 6;
  l.all_panels = l.panels.size();
  if (l.panels.size() > kMaxPanels) l.panels.resize(kMaxPanels);
}

// Per panel: its series (observers, or each run alone) and joints; the runs in order.
void PlaceSeries(const std::vector<Stat>& stats, EnsembleLayout& l) {
  l.series.assign(l.panels.size(), {});
  l.joints.assign(l.panels.size(), 1);
  for (const Stat& st : stats) {
    const size_t p = IndexIn(l.panels, st.metric);
    if (p == l.panels.size()) continue;
    if (IndexIn(l.runs, st.run) == l.runs.size()) l.runs.push_back(st.run);
    const std::string id = st.series == st.run ? "" : st.series;
    if (IndexIn(l.series[p], id) == l.series[p].size()) l.series[p].push_back(id);
    l.joints[p] = std::max(l.joints[p], st.joint + 1);
  }
  // Sweep cells in the order of their axis values (0, 1e-05, 0.0001, ...; metrics.json sorts
  // them as text), the first axis slowest; variants keep their order.
  const auto values_of = [](const std::string& label) {
    std::vector<double> v;
    for (size_t eq = label.find('='); eq != std::string::npos; eq = label.find('=', eq + 1))
      v.push_back(std::strtod(label.c_str() + eq + 1, nullptr));
    return v;
  };
  std::stable_sort(l.runs.begin(), l.runs.end(), [&](const std::string& a, const std::string& b) {
    return values_of(a) < values_of(b);
  });
  // Within a run's slot (width 0.8), one dot with its interval per series and joint, side by
  // side, in the colour of the series (an observer) or of the run (a controller variant). More
  // dots than a 1200 px panel shows apart (a sweep of 18 cells x 3 observers x 6 joints): one
  // figure per joint (small multiples), each panel then holding a run's series only.
  int widest = 1;
  for (size_t p = 0; p < l.panels.size(); ++p)
    widest = std::max(widest, static_cast<int>(l.series[p].size()) * l.joints[p]);
  for (int n : l.joints) l.most_joints = std::max(l.most_joints, n);
  constexpr size_t kMostDotsPerPanel = 150;
  l.per_joint = l.most_joints > 1 && l.runs.size() * widest > kMostDotsPerPanel;
}

// ensemble_intervals.dat's columns: panel, x, mean, low, high, series, joint, rgb.
std::vector<std::vector<double>> DotColumns(const std::vector<Stat>& stats, const EnsembleLayout& l,
                                            bool* any_identical) {
  std::vector<std::vector<double>> cols(8);
  for (const Stat& st : stats) {
    const size_t p = IndexIn(l.panels, st.metric);
    if (p == l.panels.size()) continue;
    const std::string id = st.series == st.run ? "" : st.series;
    const size_t s_index = IndexIn(l.series[p], id);
    const int per_run = static_cast<int>(l.series[p].size()) * (l.per_joint ? 1 : l.joints[p]);
    const double slot =
        static_cast<double>(l.per_joint ? s_index : s_index * l.joints[p] + st.joint);
    // One lookup for dots and key alike: an observer's (or a variant's) colour from ColourOf,
    // a user's own plugin included; a sweep cell ("name=value") is no plugin: neutral grey.
    const bool cell = id.empty() && st.run.find('=') != std::string::npos;
    const Colour c =
        cell ? Colour{"#6F6F6F", 0.435f, 0.435f, 0.435f} : ColourOf(id.empty() ? st.run : id);
    cols[0].push_back(static_cast<double>(p));
    cols[1].push_back(static_cast<double>(IndexIn(l.runs, st.run)) - 0.4 +
                      (slot + 0.5) * 0.8 / per_run);
    *any_identical = *any_identical || std::isnan(st.lo);
    cols[2].push_back(st.mean);
    cols[3].push_back(st.lo);
    cols[4].push_back(st.hi);
    cols[5].push_back(static_cast<double>(s_index));
    cols[6].push_back(st.joint + 1);
    cols[7].push_back(std::round(c.r * 255) * 65536 + std::round(c.g * 255) * 256 +
                      std::round(c.b * 255));
  }
  return cols;
}

// The y range of panel p (and joint fig, 0: all) from the intervals themselves (gnuplot's
// autoscale follows the means and cuts bars off at the top); from 0 where nothing is negative;
// a constant gets a range of its own (no "empty y range" warning). Means over orders of
// magnitude (noise levels): a log axis, where every value is positive.
std::string PanelRange(const std::vector<std::vector<double>>& cols, size_t p, int fig, bool* log) {
  double lo = INFINITY, hi = 0;
  for (size_t k = 0; k < cols[0].size(); ++k)
    if (cols[0][k] == static_cast<double>(p) && (!fig || cols[6][k] == fig)) {
      // A run whose replicates are identical has no interval (NaN): its mean counts.
      lo = std::min(lo, std::isnan(cols[3][k]) ? cols[2][k] : cols[3][k]);
      hi = std::max(hi, std::isnan(cols[4][k]) ? cols[2][k] : cols[4][k]);
    }
  if (!std::isfinite(lo)) lo = hi = 0;  // no dot of this joint in the panel
  *log = lo > 0 && hi > 100 * lo;
  char range[96];
  if (*log)
    std::snprintf(range, sizeof(range), "set yrange [%.6g:%.6g]\n", lo / 1.6, hi * 1.6);
  else if (!(hi > lo))
    std::snprintf(range, sizeof(range), "set yrange [%.6g:%.6g]\n", lo - 1, lo + 1);
  else
    std::snprintf(range, sizeof(range), "set yrange [%.6g:%.6g]\n",
                  lo >= 0 ? 0.0 : lo - 0.06 * (hi - lo), hi + 0.08 * (hi - lo));
  return range;
}

// The gnuplot commands of panel p in figure fig (0: every joint side by side).
std::string PanelCommands(const EnsembleLayout& l, const std::vector<std::vector<double>>& cols,
                          const nlohmann::json& units, size_t p, int fig) {
  const std::string& m = l.panels[p];
  const std::string name = m.substr(m.rfind('.') + 1);
  const std::string unit =
      units.contains(m) && units[m].is_string() ? units[m].get<std::string>() : "";
  // Rows of this panel (and joint): both x and y of other rows undefined keep them out of
  // the autoscaled range.
  std::string cond = "$1==" + std::to_string(p);
  if (fig) cond += " && $7==" + std::to_string(fig);
  cond = "(" + cond + " ? ";
  bool log = false;
  const std::string range = PanelRange(cols, p, fig, &log);
  const auto col = [&](int c) { return cond + "$" + std::to_string(c) + " : NaN)"; };
  // No interval (identical replicates): a bar of no width at the mean, so the dot stays.
  const auto bound = [&](int c) {
    return cond + "(valid(" + std::to_string(c) + ") ? $" + std::to_string(c) + " : $3) : NaN)";
  };
  // A key only where observers are coloured (a controller's colour is already its tic
  // label; an empty key draws a stray box).
  bool titled = false;
  for (const std::string& id : l.series[p]) titled = titled || !id.empty();
  const std::string which =
      !fig && l.joints[p] > 1
          ? "  (dots: joints 1-" + std::to_string(l.joints[p]) + " of each run, left to right)"
          : "";
  std::string gp = std::string(titled ? "set key outside right top\n" : "unset key\n") +
                   "set title " + Esc(m + which) + "\nset ylabel " +
                   Esc(name + (unit.empty()  ? ""
                               : unit == "1" ? " (dimensionless)"
                                             : " [" + unit + "]")) +
                   "\n" +
                   (log ? "set logscale y\nset format y \"10^{%T}\"\n"
                        : "unset logscale y\nset format y \"%g\"\n") +
                   range + "plot \"ensemble_intervals.dat\" using " + col(2) + ":" + col(3) + ":" +
                   bound(4) + ":" + bound(5) +
                   ":8 with yerrorbars lc rgb variable pt 7 ps 0.7 lw 1.5 notitle";
  for (const std::string& id : l.series[p])
    if (!id.empty())
      gp += ", \\\n     NaN with points pt 7 ps 1 lc rgb \"" + std::string(ColourOf(id).hex) +
            "\" title " + Esc(id);
  return gp + "\n";
}

// The x tics: one per run, a sweep cell's values one per line; `axes` gets the cells' axis names.
std::string RunTics(const std::vector<std::string>& runs, std::string* axes) {
  std::string tics = "set xtics (";
  for (size_t r = 0; r < runs.size(); ++r)
    tics +=
        (r ? ", " : "") + std::string("\"") + CellTic(runs[r], axes) + "\" " + std::to_string(r);
  return tics + ") font \",9\"\n";
}

// Light vertical lines between runs, so a dot is read against its own run's tic.
std::string RunSeparators(size_t runs) {
  std::string separators;
  for (size_t r = 1; r < runs; ++r)
    separators += "set arrow from " + std::to_string(r - 0.5) + ", graph 0 to " +
                  std::to_string(r - 0.5) + ", graph 1 nohead lc rgb \"#e4e4e4\" back\n";
  return separators;
}

std::string EnsembleCaption(const EnsembleLayout& l, const std::string& of_joint, int fig,
                            bool any_identical) {
  std::string shown = l.from_headline ? "the study's headline metrics (the others are in "
                                        "metrics.json)"
                                      : "every metric";
  if (!l.from_headline && l.all_panels > l.panels.size())
    shown = "the first " + std::to_string(l.panels.size()) + " of " + std::to_string(l.all_panels) +
            " metrics (all are in metrics.json)";
  return "Per-run ensemble statistics (metrics.json runs.*.figures" + of_joint + "): " + shown +
         ", one panel per metric with its unit on the axis (log where the means span "
         "orders of magnitude); per run (sweep cell or variant) one dot per observer "
         "(colour)" +
         (fig ? "" : " and joint, joint 1 at the left") +
         ", the dot at the mean and the 95 % interval over the seeds as its bar" +
         std::string(any_identical ? " (no bar where a run's replicates are "
                                     "bit-identical: one run repeated, a point estimate)"
                                   : "") +
         ". "
         "Constant statistics and the scoring window's start are left out. Data: "
         "ensemble_intervals.dat (one row per dot: panel, x, mean, interval, series, "
         "joint, colour)" +
         (l.per_joint ? "; one figure per joint so every dot stands apart." : ".");
}

}  // namespace

void AddEnsembleFigures(const std::string& dir, const FigureOptions& o, FigureSet& set,
                        const std::vector<std::string>& headline) {
  const nlohmann::json metrics = ReadJson((fs::path(dir) / "metrics.json").string());
  const std::vector<Stat> stats = CollectStats(metrics);
  EnsembleLayout l;
  ChoosePanels(stats, headline, l);
  if (l.panels.empty()) return;
  PlaceSeries(stats, l);
  bool any_identical = false;  // a shown bar without an interval (identical replicates)
  const std::vector<std::vector<double>> cols = DotColumns(stats, l, &any_identical);
  set.WriteData("ensemble_intervals.dat",
                {"panel", "x", "mean", "low", "high", "series", "joint", "rgb"}, cols);
  std::string axes;
  const std::string tics = RunTics(l.runs, &axes), separators = RunSeparators(l.runs.size());
  const nlohmann::json units = metrics.value("units", nlohmann::json::object());
  // One figure (per_joint: one per joint, joint 0 = all joints side by side).
  for (int fig = l.per_joint ? 1 : 0; fig <= (l.per_joint ? l.most_joints : 0); ++fig) {
    const std::string of_joint = fig ? ", joint " + std::to_string(fig) : "";
    std::string gp = "set multiplot layout " + std::to_string(l.panels.size()) +
                     ",1 title \"Ensemble means with their 95 % intervals" + of_joint + "\"\n" +
                     tics + "set xrange [-0.5:" + std::to_string(l.runs.size() - 0.5) +
                     "]\nunset grid\nset grid ytics lc rgb \"#dddddd\"\n" + separators +
                     "set xlabel " +
                     Esc(axes.empty() ? (l.runs.size() > 1 ? "variant" : "run") : axes) + "\n";
    for (size_t p = 0; p < l.panels.size(); ++p) gp += PanelCommands(l, cols, units, p, fig);
    gp += "unset multiplot\n";
    const std::string stem = "ensemble_intervals" + (fig ? "_joint" + std::to_string(fig) : "");
    set.Add({stem,
             "Ensemble means with intervals" + of_joint,
             EnsembleCaption(l, of_joint, fig, any_identical),
             {"ensemble_intervals.dat"}},
            gp, o.width, 60 + 300 * static_cast<int>(l.panels.size()));
  }
}

}  // namespace armbench::figures
