// SPDX-License-Identifier: MIT
#include "studies/collision/collision_figures.h"

#include <cmath>
#include <vector>

#include "figures/palette.h"

namespace armbench {
using nlohmann::json;

void CollisionFigures(const std::string&, const json& metrics, const figures::FigureOptions& o,
                      figures::FigureSet& set) {
  if (!metrics.contains("collision") || !metrics["collision"].contains("observers")) return;
  const json& c = metrics["collision"];
  const json& obs = c["observers"];
  // One block per observer: scale, false alarms/min, its interval, delay with misses [ms],
  // detection rate. A rate of 0 is drawn at the axis floor (log scale), said in the caption.
  std::vector<std::vector<double>> cols(7);
  std::vector<std::string> ids;
  double floor_rate = INFINITY;
  for (const auto& [id, m] : obs.items())
    for (const auto& p : m.value("operating_curve", json::array())) {
      const json& r = p["false_alarms_per_min"];
      if (r.is_number() && r.get<double>() > 0) floor_rate = std::fmin(floor_rate, r.get<double>());
    }
  if (!std::isfinite(floor_rate)) floor_rate = 0.1;
  const double floor = floor_rate / 3;
  int block = 0;
  for (const auto& [id, m] : obs.items()) {
    const json curve = m.value("operating_curve", json::array());
    int points = 0;
    for (const auto& p : curve) {
      const json& r = p["false_alarms_per_min"];
      const json& d = p["delay_with_misses_s"];
      if (!r.is_number() || !d.is_number()) continue;
      const json& ci = p["false_alarms_per_min_ci95"];
      auto at_floor = [&](double v) { return v > 0 ? v : floor; };
      cols[0].push_back(block);
      cols[1].push_back(p.value("scale", NAN));
      cols[2].push_back(at_floor(r.get<double>()));
      cols[3].push_back(ci[0].is_number() ? at_floor(ci[0].get<double>()) : floor);
      cols[4].push_back(ci[1].is_number() ? at_floor(ci[1].get<double>()) : floor);
      cols[5].push_back(1e3 * d.get<double>());
      cols[6].push_back(p["detection_rate"].is_number() ? p["detection_rate"].get<double>() : NAN);
      ++points;
    }
    if (points) ids.push_back(id), ++block;
  }
  if (ids.empty()) return;
  const std::string stem = "collision_operating_curve";
  set.WriteData(stem + ".dat",
                {"observer_block", "threshold_scale", "false_alarms_per_min", "ci95_low",
                 "ci95_high", "delay_with_misses_ms", "detection_rate"},
                cols, 0);
  std::string gp = "set title " +
                   figures::GpLabel("Operating curve: false alarms vs detection delay") +
                   "\nset logscale x\nset xlabel \"false alarms per minute (collision-free test "
                   "runs)\"\nset ylabel \"mean detection delay, misses at window end [ms]\"\n"
                   "set key top right\nset grid\nplot ";
  for (size_t b = 0; b < ids.size(); ++b) {
    const std::string colour = figures::ColourOf(ids[b]).hex;
    gp += std::string(b ? ", " : "") + "\"" + stem + ".dat\" index " + std::to_string(b) +
          " using 3:6:4:5 with xerrorbars pt 7 ps 0.8 lc rgb \"" + colour +
          "\" notitle, \"\" index " + std::to_string(b) + " using 3:6 with lines lw 2 lc rgb \"" +
          colour + "\" title " + figures::GpLabel(ids[b]) + ", \"\" index " + std::to_string(b) +
          " using 3:6:(sprintf(\"%g\", $2)) with labels offset 1.2,0.6 font \",8\" tc rgb \"" +
          colour + "\" notitle";
  }
  gp += "\n";
  char cap[900];
  std::snprintf(
      cap, sizeof(cap),
      "Per observer, one point per threshold scale (labelled; 1 = the calibrated thresholds): "
      "false alarms per minute on %.0f s of collision-free test runs (blocks of %.3g s with an "
      "alarm, bars: 95 %% Wilson interval) against the mean detection delay over the %d scored "
      "events of this run, each miss counted at its window's end. A rate of 0 is drawn at %.3g "
      "/min (the axis is logarithmic). Down and left is better; one seed: a point estimate.",
      c.value("test", json::object()).value("scored_s", 0.0),
      c.value("test", json::object()).value("block_s", 0.0), obs.begin()->value("events_scored", 0),
      floor);
  set.Add({stem, "Collision detection: operating curve per observer", cap, {stem + ".dat"}}, gp,
          o.width, 700);
}

}  // namespace armbench
