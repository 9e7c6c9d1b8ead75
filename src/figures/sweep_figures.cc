// Sweeps: the regime map (for each claim, its verdict in every cell of the first two sweep
// axes, with "k of n" joints where summary.csv has the count). Ensembles: every object in
// metrics.json with a numeric "mean" and an interval ("interval"/"ci"/"ci95": [lo, hi], or
// "lo"/"hi") drawn as a mean with its interval bar; nothing is drawn when there is none.
#include <algorithm>
#include <cmath>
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
// Tic labels are format strings in gnuplot: a literal % must be %%.
std::string TicLabel(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '%' ? std::string("%%") : std::string(1, c);
  return GpLabel(o);
}

struct Interval {
  std::string name;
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

void Collect(const nlohmann::json& j, const std::string& path, std::vector<Interval>& out) {
  if (j.is_object()) {
    double lo = 0, hi = 0;
    if (j.contains("mean") && j["mean"].is_number() && IntervalOf(j, &lo, &hi)) {
      out.push_back({path, j["mean"].get<double>(), lo, hi});
      return;
    }
    for (const auto& [k, v] : j.items()) Collect(v, path.empty() ? k : path + "." + k, out);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) Collect(j[i], path + "[" + std::to_string(i) + "]", out);
  }
}

// "T1: <claim text>" from the first child's claims ledger (metrics.json runs.<child>.table2),
// else the bare id.
std::string ClaimText(const nlohmann::json& metrics, const std::string& id) {
  if (metrics.contains("runs") && metrics["runs"].is_object())
    for (const auto& [label, run] : metrics["runs"].items()) {
      const nlohmann::json claims =
          run.value("table2", nlohmann::json::object()).value("claims", nlohmann::json::array());
      for (const auto& c : claims)
        if (c.is_object() && c.value("id", "") == id && c.contains("claim") &&
            c["claim"].is_string())
          return id + ": " + c["claim"].get<std::string>();
    }
  return id;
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
  // Cell labels in sweep order.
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
  // A claim of a row is a boolean (one seed per cell) or, for a sweep of ensembles, an object
  // with a three-valued verdict and the counts of joints reproduced / undecided / contradicted.
  std::vector<std::string> claims;
  for (const auto& [k, v] : rows[0].items())
    if (v.is_boolean() || (v.is_object() && v.contains("verdict"))) claims.push_back(k);
  const bool three_valued = !claims.empty() && rows[0][claims[0]].is_object();
  if (claims.empty()) return;
  // Joint counts per cell from summary.csv (<claim>_joints), when present.
  std::map<std::pair<std::string, std::string>, std::vector<double>> counts;
  const fs::path summary = fs::path(dir) / "summary.csv";
  if (fs::exists(summary)) {
    const CsvTable t = CsvTable::Read(summary.string());
    if (t.Has(axes[0]) && t.Has(axes[1]))
      for (size_t r = 0; r < t.rows(); ++r) {
        std::vector<double> c;
        for (const auto& id : claims)
          c.push_back(t.Has(id + "_joints") ? t.Col(id + "_joints")[r] : NAN);
        counts[{t.Text(axes[0])[r], t.Text(axes[1])[r]}] = c;
      }
  }
  const int n = scenario.value("reference", nlohmann::json::object()).contains("offset")
                    ? static_cast<int>(scenario["reference"]["offset"].size())
                    : 0;
  std::vector<std::vector<double>> cols(2 + 2 * claims.size());
  for (const auto& r : rows) {
    const std::string x = r["axes"].value(axes[0], ""), y = r["axes"].value(axes[1], "");
    cols[0].push_back(std::find(values[0].begin(), values[0].end(), x) - values[0].begin());
    cols[1].push_back(std::find(values[1].begin(), values[1].end(), y) - values[1].begin());
    for (size_t c = 0; c < claims.size(); ++c) {
      const nlohmann::json v =
          r.contains("failed") ? nlohmann::json() : r.value(claims[c], nlohmann::json());
      if (v.is_object()) {  // reproduced 1, undecided 0.5, contradicted 0; joints reproduced
        const std::string verdict = v.value("verdict", "");
        cols[2 + 2 * c].push_back(verdict == "reproduced"     ? 1
                                  : verdict == "undecided"    ? 0.5
                                  : verdict == "contradicted" ? 0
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
  std::vector<std::string> header{axes[0] + "_index", axes[1] + "_index"};
  for (const auto& c : claims) {
    header.push_back(c + ".holds(1/0)");
    header.push_back(c + ".joints");
  }
  set.WriteData("regime_map.dat", header, cols);
  std::string xt = "set xtics (", yt = "set ytics (";
  for (size_t i = 0; i < values[0].size(); ++i)
    xt += (i ? ", " : "") + TicLabel(values[0][i]) + " " + std::to_string(i);
  for (size_t i = 0; i < values[1].size(); ++i)
    yt += (i ? ", " : "") + TicLabel(values[1][i]) + " " + std::to_string(i);
  std::string gp = "set multiplot layout " + std::to_string(claims.size()) +
                   ",1 title \"Where the claims hold (green: reproduced on every joint" +
                   (three_valued ? ", grey: undecided, red: contradicted" : "") + ")\"\n" + xt +
                   ")\n" + yt + ")\nset xlabel " + Esc(axes[0]) + "\nset ylabel " + Esc(axes[1]) +
                   "\nset palette defined (0 \"#F4A582\", 0.5 \"#D9D9D9\", 1 \"#A6DBA0\")\n"
                   "set cbrange [0:1]\n"
                   "unset colorbox\nunset grid\nunset key\nset xrange [-0.5:" +
                   std::to_string(values[0].size() - 0.5) +
                   "]\nset yrange [-0.5:" + std::to_string(values[1].size() - 0.5) + "]\n";
  for (size_t c = 0; c < claims.size(); ++c) {
    const std::string v = std::to_string(3 + 2 * c), k = std::to_string(4 + 2 * c);
    gp += "set title " + Esc(ClaimText(metrics, claims[c])) + "\n";
    gp += "plot \"regime_map.dat\" using 1:2:" + v + " with image notitle, \"\" using 1:2:(valid(" +
          k + ") ? sprintf(\"%d of " + std::to_string(n) + "\", int($" + k + ")) : ($" + v +
          "==1 ? \"holds\" : ($" + v + "==0.5 ? \"undecided\" : \"no\"))) with labels notitle\n";
  }
  set.Add({"regime_map",
           "Regime map: where each claim holds",
           "Verdict of each claim in every cell of the sweep (" + axes[0] + " x " + axes[1] +
               "): green where it holds on every joint, red where not, with the number of joints "
               "on which it holds" +
               (three_valued
                    ? " (reproduced); each cell is an ensemble of seeds and its verdict comes from "
                      "the 95 % intervals of the paired differences (grey: undecided)."
                    : " (summary.csv). Each cell is one seed: a point estimate."),
           {"regime_map.dat"}},
          gp, o.width, 300 * static_cast<int>(claims.size()) + 60);
}

void AddEnsembleFigures(const std::string& dir, const FigureOptions& o, FigureSet& set) {
  const nlohmann::json metrics = ReadJson((fs::path(dir) / "metrics.json").string());
  std::vector<Interval> found;
  Collect(metrics, "", found);
  if (found.empty()) return;
  constexpr size_t kMaxShown = 40;
  if (found.size() > kMaxShown) found.resize(kMaxShown);
  std::vector<std::vector<double>> cols(4);
  std::string yt = "set ytics (";
  for (size_t i = 0; i < found.size(); ++i) {
    cols[0].push_back(static_cast<double>(i));
    cols[1].push_back(found[i].mean);
    cols[2].push_back(found[i].lo);
    cols[3].push_back(found[i].hi);
    yt += (i ? ", " : "") + TicLabel(found[i].name) + " " + std::to_string(i);
  }
  set.WriteData("ensemble_intervals.dat", {"index", "mean", "low", "high"}, cols);
  std::string gp = yt + ") font \",8\"\nset yrange [-1:" + std::to_string(found.size()) +
                   "]\nset xlabel \"value (units of each metric)\"\nset title \"Ensemble means "
                   "with their intervals\"\nplot \"ensemble_intervals.dat\" using 2:1:3:4 with "
                   "xerrorbars pt 7 lc rgb \"" +
                   std::string(ColourOf("stsmo").hex) + "\" title \"mean, interval\"\n";
  set.Add({"ensemble_intervals",
           "Ensemble means with intervals",
           "Every ensemble statistic in metrics.json (an object with a mean and an interval), "
           "mean with its interval bar" +
               std::string(found.size() == kMaxShown ? " (first 40)" : "") + ".",
           {"ensemble_intervals.dat"}},
          gp, o.width, 40 + 22 * static_cast<int>(found.size()) + 100);
}

}  // namespace armbench::figures
