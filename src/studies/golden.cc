// SPDX-License-Identifier: MIT
#include "studies/golden.h"

#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace armbench {
using nlohmann::json;

namespace {

bool ExactKey(const std::string& key) {
  return key == "verdict" || key == "counts" || key == "holds" || key == "draws" ||
         key == "replicates";
}

// Floors for figures that a change of floating-point order moves at chatter level.
double AbsoluteFloor(const std::string& path) {
  // The same chatter as a percentage of the initial error: 1e-5 rad of a >= 1 rad step, with a
  // margin (an FMA build moved SOFPD+S's 8.9e-5 % overshoot to 7.2e-5 %).
  if (path.find("overshoot_percent") != std::string::npos) return 1e-3;  // %
  if (path.find("final_error") != std::string::npos ||
      path.find("overshoot") != std::string::npos || path.find("sync_error") != std::string::npos)
    return 1e-5;  // rad: the finite-time laws chatter at ~2e-6 rad near zero
  if (path.find("settling") != std::string::npos ||
      path.find("precision_time") != std::string::npos)
    return 2e-3;  // s: two physics steps
  return 1e-12;
}

double Tolerance(const std::string& path, double value, double se) {
  return std::max(
      {kGoldenStandardErrors * se, kGoldenRelativeFloor * std::fabs(value), AbsoluteFloor(path)});
}

void AddFigure(json& figures, const std::string& path, double value, double se) {
  figures[path] = {{"value", value}, {"se", se}, {"tolerance", Tolerance(path, value, se)}};
}

// Ensemble results: the "figures" summaries and the exact verdicts/counts.
void WalkEnsemble(const json& v, const std::string& path, json& figures, json& exact) {
  if (!v.is_object() && !v.is_array()) return;
  if (v.is_array()) {
    for (size_t i = 0; i < v.size(); ++i)
      WalkEnsemble(v[i], path + "[" + std::to_string(i) + "]", figures, exact);
    return;
  }
  for (auto it = v.begin(); it != v.end(); ++it) {
    const std::string p = path.empty() ? it.key() : path + "." + it.key();
    if (it.key() == "figures" && it.value().is_object()) {
      for (auto f = it.value().begin(); f != it.value().end(); ++f)
        if (f.value()["n"].get<int>() > 0)
          AddFigure(figures, p + "." + f.key(), f.value()["mean"], f.value()["se"]);
    } else if (ExactKey(it.key())) {
      exact[p] = it.value();
    } else {
      WalkEnsemble(it.value(), p, figures, exact);
    }
  }
}

// Single runs: every number, and the exact verdicts.
void WalkSingle(const json& v, const std::string& path, json& figures, json& exact) {
  if (v.is_number()) {
    AddFigure(figures, path, v.get<double>(), 0);
  } else if (v.is_array()) {
    for (size_t i = 0; i < v.size(); ++i)
      WalkSingle(v[i], path + "[" + std::to_string(i) + "]", figures, exact);
  } else if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it) {
      const std::string p = path.empty() ? it.key() : path + "." + it.key();
      if (it.key() == "verdict" || it.key() == "held" || it.key() == "bound_eq22_held")
        exact[p] = it.value();
      else
        WalkSingle(it.value(), p, figures, exact);
    }
  }
}

std::string Num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.10g", x);
  return buf;
}

// "+3.2 %" of the old value; "from 0" when the old value is zero.
std::string RelativeChange(double old_value, double new_value) {
  if (old_value == 0) return "from 0";
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%+.3g %%", 100 * (new_value - old_value) / std::fabs(old_value));
  return buf;
}

std::string Describe(const json& id) {
  const auto text = [&id](const char* key) {
    return id.contains(key) && id[key].is_string() ? id[key].get<std::string>() : std::string("?");
  };
  const int seeds = id.value("seeds", 0);
  return "'" + text("scenario") + "' (study " + text("study") + ", " + std::to_string(seeds) +
         (seeds == 1 ? " seed" : " seeds") + ")";
}

void CheckIdentity(const json& golden, const json& metrics, const json& identity) {
  if (golden.contains("identity") && golden["identity"].is_object()) {
    const json& pinned = golden["identity"];
    for (const char* key : {"scenario", "study", "seeds", "replicates"})
      if (pinned.contains(key) && identity.contains(key) && pinned[key] != identity[key])
        throw InputError(std::string("golden file: pins ") + Describe(pinned) +
                         ", the result is " + Describe(identity) + " (" + key +
                         " differs); compare with the golden file of that run");
    return;
  }
  // An older golden file: no identity, so judge by what it pins.
  const json& exact = golden["exact"];
  if (exact.contains("ensemble.replicates") && exact["ensemble.replicates"] != identity["replicates"])
    throw InputError("golden file: pins " + exact["ensemble.replicates"].dump() +
                     " replicates, the result has " + identity["replicates"].dump() +
                     "; compare with the golden file of that run");
  const json fresh = MakeGolden(metrics, "");
  size_t absent = 0, pinned = 0;
  for (const char* part : {"figures", "exact"})
    for (auto it = golden[part].begin(); it != golden[part].end(); ++it, ++pinned)
      absent += fresh[part].contains(it.key()) ? 0 : 1;
  if (pinned > 0 && 2 * absent > pinned)
    throw InputError("golden file: " + std::to_string(absent) + " of " + std::to_string(pinned) +
                     " pinned figures are absent from the result '" +
                     identity.value("scenario", std::string("?")) +
                     "': a golden file of another study or scenario");
}

}  // namespace

json GoldenIdentity(const json& metrics, const json& scenario) {
  json id = json::object();
  if (metrics.contains("name") && metrics["name"].is_string()) id["scenario"] = metrics["name"];
  if (scenario.is_object() && scenario.contains("report") && scenario["report"].is_string())
    id["study"] = scenario["report"];
  const json ensemble = metrics.is_object() ? metrics.value("ensemble", json()) : json();
  const bool counted = ensemble.is_object() && ensemble.contains("seeds") &&
                       ensemble["seeds"].is_number_integer() &&
                       ensemble.contains("replicates") && ensemble["replicates"].is_number_integer();
  id["seeds"] = counted ? ensemble["seeds"].get<int>() : 1;
  id["replicates"] = counted ? ensemble["replicates"].get<int>() : 1;
  return id;
}


json MakeGolden(const json& metrics, const std::string& about, const json& identity) {
  json figures = json::object(), exact = json::object();
  const bool ensemble = metrics.contains("ensemble");
  if (ensemble)
    WalkEnsemble(metrics, "", figures, exact);
  else
    WalkSingle(metrics, "", figures, exact);
  json golden = {{"format", 2},
          {"about", about},
          {"kind", ensemble ? "ensemble" : "single"},
          {"tolerance_rule", ensemble ? "max(4 SE, 1e-6 |mean|, floor) per figure mean"
                                      : "max(1e-6 |value|, floor) per figure"},
          {"figures", figures},
          {"exact", exact}};
  if (!identity.is_null()) golden["identity"] = identity;
  return golden;
}

std::vector<std::string> CheckGolden(const json& golden, const json& metrics,
                                     const json& identity, std::vector<std::string>* notes) {
  if (!golden.is_object() || golden.value("format", 0) != 2 || !golden.contains("figures") ||
      !golden["figures"].is_object() || !golden.contains("exact") || !golden["exact"].is_object())
    throw InputError(
        "golden file: expected format 2 with figures and exact (write one with "
        "armbench check RESULT_DIR --write GOLDEN.json)");
  for (auto it = golden["figures"].begin(); it != golden["figures"].end(); ++it)
    if (!it.value().is_object() || !it.value().contains("value") ||
        !it.value()["value"].is_number() || !it.value().contains("tolerance") ||
        !it.value()["tolerance"].is_number())
      throw InputError("golden file: figures." + it.key() +
                       ": expected {\"value\": number, \"tolerance\": number}");
  CheckIdentity(golden, metrics, identity);
  const json fresh = MakeGolden(metrics, "");
  std::vector<std::string> diffs;
  const json& old_f = golden["figures"];
  const json& new_f = fresh["figures"];
  for (auto it = old_f.begin(); it != old_f.end(); ++it) {
    if (!new_f.contains(it.key())) {
      diffs.push_back(it.key() + ": old " + Num(it.value()["value"]) + ", new missing");
      continue;
    }
    const double a = it.value()["value"], b = new_f[it.key()]["value"],
                 tol = it.value()["tolerance"];
    if (!(std::fabs(a - b) <= tol))
      diffs.push_back(it.key() + ": old " + Num(a) + ", new " + Num(b) + " (" +
                      RelativeChange(a, b) + "), tolerance " + Num(tol));
  }
  for (auto it = golden["exact"].begin(); it != golden["exact"].end(); ++it) {
    const json& now = fresh["exact"].contains(it.key()) ? fresh["exact"][it.key()] : json();
    if (now != it.value())
      diffs.push_back(it.key() + ": old " + it.value().dump() + ", new " +
                      (now.is_null() ? std::string("missing") : now.dump()) + ", exact");
  }
  if (notes)
    for (auto it = new_f.begin(); it != new_f.end(); ++it)
      if (!old_f.contains(it.key())) notes->push_back(it.key() + ": new figure, not pinned");
  return diffs;
}

}  // namespace armbench
