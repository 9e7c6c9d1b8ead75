// SPDX-License-Identifier: MIT
// An interval over replicates as metrics.json holds it: {mean, se, n, ci95: [low, high] or null}
// and, for bit-identical replicates (one run repeated), "identical": true with ci95 null, so a
// reader never mistakes a repeated run for a zero-width interval.
#pragma once

#include <nlohmann/json.hpp>

#include "stats/summary.h"

namespace armbench {

inline nlohmann::json IntervalCell(const stats::Interval& i) {
  nlohmann::json c{{"mean", i.estimate}, {"se", i.se}, {"n", i.n}};
  c["ci95"] = i.defined ? nlohmann::json{i.low, i.high} : nlohmann::json(nullptr);
  if (i.identical) c["identical"] = true;
  return c;
}

// The interval IntervalCell wrote (se and n included).
inline stats::Interval IntervalFromCell(const nlohmann::json& c) {
  stats::Interval i;
  i.estimate = c["mean"].get<double>();
  i.low = i.high = i.estimate;
  i.se = c.value("se", 0.0);
  i.n = c.value("n", 0);
  i.defined = !c["ci95"].is_null();
  if (i.defined) i.low = c["ci95"][0], i.high = c["ci95"][1];
  i.identical = c.value("identical", false);
  return i;
}

}  // namespace armbench
