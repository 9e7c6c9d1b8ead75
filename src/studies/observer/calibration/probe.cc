// SPDX-License-Identifier: MIT
#include "studies/observer/calibration/probe.h"

#include <cctype>
#include <cstdio>

#include "core/error.h"
#include "runner/batch.h"
#include "runner/metrics.h"
#include "runner/runner.h"
#include "scenario/json_path.h"
#include "studies/observer/observer_study.h"

namespace armbench::calibration {
using nlohmann::json;

const json* FindPath(const json& doc, const std::string& path) {
  const json* node = &doc;
  size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {  // an array index
      const size_t close = path.find(']', i);
      if (close == std::string::npos || close == i + 1) return nullptr;
      const std::string digits = path.substr(i + 1, close - i - 1);
      for (char c : digits)
        if (!std::isdigit(static_cast<unsigned char>(c))) return nullptr;
      const size_t k = std::stoul(digits);
      if (!node->is_array() || k >= node->size()) return nullptr;
      node = &(*node)[k];
      i = close + 1;
      if (i < path.size() && path[i] == '.') ++i;
      continue;
    }
    const size_t end = path.find_first_of(".[", i);
    const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (key.empty() || !node->is_object() || !node->contains(key)) return nullptr;
    node = &(*node)[key];
    i = end == std::string::npos ? path.size() : end + (path[end] == '.');
  }
  return node;
}

double Statistic(const json& metrics, const std::string& path, const std::string& origin) {
  const json* node = FindPath(metrics, path);
  if (!node) throw InputError(origin + ": no figure '" + path + "' in the run's metrics.json");
  if (node->is_number()) return node->get<double>();
  if (node->is_array() && !node->empty()) {
    double sum = 0;
    for (const json& v : *node) {
      if (!v.is_number())
        throw InputError(origin + ": '" + path + "' in metrics.json holds a non-number");
      sum += v.get<double>();
    }
    return sum / static_cast<double>(node->size());
  }
  throw InputError(origin + ": '" + path +
                   "' in metrics.json is neither a number nor an array of numbers");
}

Scenario ProbeScenario(const Scenario& base, const Settings& settings, std::uint64_t seed) {
  json doc = base.raw;
  doc.erase("ensemble");
  doc.erase("variants");
  doc.erase("sweep");
  for (const Setting& s : settings) SetJsonPath(doc, s.path, s.value, base.file + ": " + s.path);
  doc["seed"] = seed;
  return ParseScenario(doc, base.file, base.studies);
}

Scenario ProbeScenario(const Scenario& base, const std::string& parameter, double value,
                       std::uint64_t seed) {
  return ProbeScenario(base, Settings{{parameter, value}}, seed);
}

std::string SettingsText(const Settings& settings) {
  auto num = [](double v) {
    char buf[40];
    std::snprintf(buf, sizeof(buf), "%.4g", v);
    return std::string(buf);
  };
  std::string text;
  for (const Setting& s : settings) {
    if (!text.empty()) text += ", ";
    text += s.path + " = ";
    if (s.value.is_array()) {
      text += "[";
      for (size_t i = 0; i < s.value.size(); ++i)
        text += (i ? ", " : "") + num(s.value[i].get<double>());
      text += "]";
    } else {
      text += num(s.value.get<double>());
    }
  }
  return text;
}

json ProbeMetrics(const Scenario& probe) {
  PreparedRun run = PrepareRun(probe);
  RunOutput o = ExecuteRun(run);
  json m = ComputeMetrics(run, o.record);
  RunAnalysis table2;  // the observer study's Table 2 (studies/observer/)
  AnalyzeTable2Run(MakeRunView(run, 0, "", false, o.record, m), table2);
  MergeInto(m, table2.metrics);
  return m;
}

}  // namespace armbench::calibration
