// SPDX-License-Identifier: MIT
#include "studies/collision/collision_report.h"

#include <cmath>
#include <cstdio>

#include "core/number_text.h"

namespace armbench {
namespace {

using json = nlohmann::json;

double Get(const json& j, const char* key) {
  return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : NAN;
}

// Largest per-joint maximum and the RMS over joints of the per-joint RMS.
void ErrorSummary(const json& o, double* mx, double* rms) {
  *mx = 0;
  double sq = 0;
  int n = 0;
  for (const auto& v : o.at("ext_error_max"))
    if (v.is_number()) *mx = std::fmax(*mx, v.get<double>());
  for (const auto& v : o.at("ext_error_rms"))
    if (v.is_number()) sq += v.get<double>() * v.get<double>(), ++n;
  *rms = n ? std::sqrt(sq / n) : NAN;
}

std::string NumberCell(double v, const char* fmt) {
  if (!std::isfinite(v)) return "-";
  return ReadableNumber(fmt, v);
}

const char* kHeader =
    "observer        estimate               detected   delay mean/max [ms]   false alarms/min "
    "[95 %]   AUC      isolation largest/link   ext err max/RMS [N m]\n";

std::string IntervalCellText(const json& o, const char* key, const char* fmt) {
  if (!o.contains(key) || !o.at(key).is_array() || o.at(key).size() != 2 ||
      !o.at(key)[0].is_number() || !o.at(key)[1].is_number())
    return "";
  return "[" + NumberCell(o.at(key)[0].get<double>(), fmt) + ", " +
         NumberCell(o.at(key)[1].get<double>(), fmt) + "]";
}

}  // namespace

std::string FormatCollisionTable(const json& c, const std::string& name) {
  std::string t;
  char b[640];
  const json& test = c.value("test", json::object());
  const json& cal = c.value("calibration", json::object());
  std::snprintf(b, sizeof(b),
                "Collision detection, %s: %d events (%d masked), guard %.2g s; thresholds from %d "
                "collision-free calibration runs (%.1f s), false alarms on %d collision-free test "
                "runs (%.1f s, %d blocks of %.3g s); one seed: a point estimate\n",
                name.c_str(), c.value("events", 0), c.value("events_masked", 0), Get(c, "guard_s"),
                cal.value("runs", 0), Get(cal, "scored_s"), test.value("runs", 0),
                Get(test, "scored_s"), static_cast<int>(test.value("blocks", 0.0)),
                Get(test, "block_s"));
  t += b;
  t += kHeader;
  for (auto it = c.at("observers").begin(); it != c.at("observers").end(); ++it) {
    const json& o = it.value();
    double mx, rms;
    ErrorSummary(o, &mx, &rms);
    const std::string fa = NumberCell(Get(o, "false_alarms_per_min"), "%.2f") + " " +
                           IntervalCellText(o, "false_alarms_per_min_ci95", "%.2f");
    const std::string iso = NumberCell(Get(o, "isolation_rate"), "%.3f") + " / " +
                            NumberCell(Get(o, "link_isolation_rate"), "%.3f");
    std::snprintf(b, sizeof(b), "%-15s %-22s %3d / %-3d  %8s / %-8s   %-25s %-8s %-24s %s / %s\n",
                  it.key().c_str(), o.at("estimate").get<std::string>().c_str(),
                  o.value("detected", 0), o.value("events_scored", 0),
                  NumberCell(1e3 * Get(o, "delay_mean_s"), "%.1f").c_str(),
                  NumberCell(1e3 * Get(o, "delay_max_s"), "%.1f").c_str(), fa.c_str(),
                  NumberCell(Get(o, "auc"), "%.4f").c_str(), iso.c_str(),
                  NumberCell(mx, "%.2f").c_str(), NumberCell(rms, "%.3f").c_str());
    t += b;
  }
  t += "thresholds per joint [N m] (" +
       std::string(c.at("observers").begin()->value("threshold_from", "")) + "):\n";
  for (auto it = c.at("observers").begin(); it != c.at("observers").end(); ++it) {
    std::snprintf(b, sizeof(b), "  %-13s", it.key().c_str());
    t += b;
    for (const auto& v : it.value().at("threshold"))
      t += " " + NumberCell(v.is_number() ? v.get<double>() : NAN, "%.3g");
    t += "\n";
  }
  t += "operating curve (threshold scale: false alarms/min, mean delay with misses at the window's "
       "end [ms]):\n";
  for (auto it = c.at("observers").begin(); it != c.at("observers").end(); ++it) {
    std::snprintf(b, sizeof(b), "  %-13s", it.key().c_str());
    t += b;
    for (const auto& p : it.value().value("operating_curve", json::array()))
      t += " " + NumberCell(Get(p, "scale"), "%.2g") + ": " +
           NumberCell(Get(p, "false_alarms_per_min"), "%.3g") + ", " +
           NumberCell(1e3 * Get(p, "delay_with_misses_s"), "%.1f") + ";";
    t += "\n";
  }
  return t;
}

std::string CollisionEnsembleTable(const json& figures, const json& first, size_t replicates) {
  std::string t;
  char b[512];
  std::snprintf(
      b, sizeof(b),
      "Collision detection over %zu replicates (each its own seed: noise and random impacts): mean "
      "+- 95 %% half-width over replicates\n",
      replicates);
  t += b;
  t += "observer        detection rate     delay mean [ms]    false alarms/min   AUC"
       "                isolation          link isolation     ext err RMS j1..n mean [N m]\n";
  auto fig = [&](const std::string& path) -> std::string {
    if (!figures.contains(path)) return "-";
    const json& f = figures.at(path);
    const double m = Get(f, "mean");
    if (!std::isfinite(m)) return "-";
    const bool ci = f.contains("ci95") && f.at("ci95").is_array();
    const double half =
        ci ? 0.5 * (f.at("ci95")[1].get<double>() - f.at("ci95")[0].get<double>()) : NAN;
    char c[64];
    if (ci)
      std::snprintf(c, sizeof(c), "%.4g+-%.2g", m, half);
    else
      std::snprintf(c, sizeof(c), "%.4g", m);
    return c;
  };
  auto scaled = [&](const std::string& path, double k) -> std::string {
    if (!figures.contains(path) || !figures.at(path).at("mean").is_number()) return "-";
    const json& f = figures.at(path);
    char c[64];
    if (f.contains("ci95") && f.at("ci95").is_array())
      std::snprintf(c, sizeof(c), "%.4g+-%.2g", k * f.at("mean").get<double>(),
                    k * 0.5 * (f.at("ci95")[1].get<double>() - f.at("ci95")[0].get<double>()));
    else
      std::snprintf(c, sizeof(c), "%.4g", k * f.at("mean").get<double>());
    return c;
  };
  const json& obs = first.at("collision").at("observers");
  for (auto it = obs.begin(); it != obs.end(); ++it) {
    const std::string p = "collision.observers." + it.key() + ".";
    std::string err;
    for (size_t j = 0; j < it.value().at("ext_error_rms").size(); ++j)
      err += (j ? " " : "") + fig(p + "ext_error_rms[" + std::to_string(j) + "]");
    std::snprintf(b, sizeof(b), "%-15s %-18s %-18s %-18s %-18s %-18s %-18s %s\n", it.key().c_str(),
                  fig(p + "detection_rate").c_str(), scaled(p + "delay_mean_s", 1e3).c_str(),
                  fig(p + "false_alarms_per_min").c_str(), fig(p + "auc").c_str(),
                  fig(p + "isolation_rate").c_str(), fig(p + "link_isolation_rate").c_str(),
                  err.c_str());
    t += b;
  }
  return t;
}

}  // namespace armbench
