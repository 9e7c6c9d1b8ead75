// SPDX-License-Identifier: MIT
#include "studies/collision/collision_clip.h"

#include <cmath>
#include <cstdio>

namespace armbench {

void MarkDetections(const nlohmann::json& collision, video::Track& track) {
  const nlohmann::json& obs = collision.at("observers");
  if (obs.empty()) return;
  auto chosen = obs.begin();
  for (auto it = obs.begin(); it != obs.end(); ++it)
    if (it.value().at("estimate") == "residual") {
      chosen = it;
      break;
    }
  // Column of the chosen observer: "tau_ext" first, then the observers in scenario order.
  int column = -1;
  for (size_t c = 1; c < track.columns.size(); ++c)
    if (track.columns[c] == chosen.key()) column = static_cast<int>(c);
  if (column < 0) return;
  track.limit_column = column;
  track.limits.clear();
  for (const auto& v : chosen.value().at("threshold"))
    track.limits.push_back(v.is_number() ? v.get<double>() : INFINITY);
  double first = INFINITY;
  for (const auto& e : chosen.value().at("per_event"))
    if (e.at("delay").is_number())
      first = std::fmin(first, e.at("onset").get<double>() + e.at("delay").get<double>());
  char b[160];
  if (std::isfinite(first))
    std::snprintf(b, sizeof(b), "; %s: first alarm at %.3f s", chosen.key().c_str(), first);
  else
    std::snprintf(b, sizeof(b), "; %s: no alarm", chosen.key().c_str());
  track.subtitle += b;
}

}  // namespace armbench
