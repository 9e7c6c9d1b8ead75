// SPDX-License-Identifier: MIT
// One run of a scenario at a chosen value of one numeric field and a chosen seed, reduced to
// one statistic of its metrics.json: the function a calibration fits.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace armbench::calibration {

// The JSON node at a dotted path ("sensors.position.noise_std", "observers.linear.
// tau_error_rms", "controller.kp[2]"); nullptr when the path does not exist.
const nlohmann::json* FindPath(const nlohmann::json& doc, const std::string& path);

// The statistic at `path` of a metrics document: the number there, or the mean of the numbers
// of an array there (e.g. the mean over joints of a per-joint figure). Throws InputError naming
// `origin` when the path does not exist or does not hold numbers.
double Statistic(const nlohmann::json& metrics, const std::string& path, const std::string& origin);

// Values given to scenario fields: {path, JSON value} (a number, or an array for a per-joint
// field set joint by joint).
struct Setting {
  std::string path;
  nlohmann::json value;
};
using Settings = std::vector<Setting>;

// A single run of `base` (its ensemble, variants and sweep removed) with the settings applied
// and the given seed. Throws InputError.
Scenario ProbeScenario(const Scenario& base, const Settings& settings, std::uint64_t seed);
// The same with one number at `parameter`.
Scenario ProbeScenario(const Scenario& base, const std::string& parameter, double value,
                       std::uint64_t seed);

// "path = value, path = [v1, ...]" with 4 significant digits, for reports.
std::string SettingsText(const Settings& settings);

// The metrics.json of that run (with the observer study's table2 when the scenario has one).
// Throws RunFailed when the run diverges.
nlohmann::json ProbeMetrics(const Scenario& probe);

}  // namespace armbench::calibration
