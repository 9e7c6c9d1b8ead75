// The round-off check of a single run (scenario section roundoff_check): the same run, same
// seed, repeated `runs` times with a seeded last-bits perturbation of its initial angles
// (initial.perturbation = roundoff_check.size, perturbation_draw 1..runs), metrics only. Beside
// every figure of the unperturbed run it records the spread the perturbation causes: what a
// change of floating-point evaluation order (another compiler, FMA, a reordered rigid-body
// evaluation) may move it by, so that a difference inside that spread is not read as a result.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runner/batch.h"
#include "scenario/scenario.h"

namespace armbench {

// The scenario of copy `draw` (1-based) of the check: `s` with initial.perturbation = size and
// perturbation_draw = draw, the check itself off.
Scenario RoundoffCopyScenario(const Scenario& s, int draw);

// Runs the copies on opt.jobs threads with opt.post_run (the study's analysis) and returns
// metrics["roundoff_check"] = {runs, size, failed, figures: {path: {value, min, max, spread,
// runs}}}: per figure of `metrics` (the unperturbed run), the range over the unperturbed run
// and every copy, spread = max - min, and every run's value (runs[0] the unperturbed run, null
// where a copy failed). A copy that fails is named in `failed`.
nlohmann::json RunRoundoffCheck(const Scenario& s, const BatchOptions& opt,
                                const nlohmann::json& metrics);

// The spread of one figure path ("table2.max_error.improvement_percent[2]"); 0 when unknown.
double RoundoffSpread(const nlohmann::json& check, const std::string& path);
// [min, max] of a figure over the runs; both the value when unknown.
std::pair<double, double> RoundoffRange(const nlohmann::json& check, const std::string& path,
                                        double value);

// runs[] of a figure (NaN where missing); empty when unknown.
std::vector<double> RoundoffRuns(const nlohmann::json& check, const std::string& path);

// The printed summary: how many figures move at all, and the largest relative spreads.
std::string FormatRoundoffCheck(const nlohmann::json& check);

}  // namespace armbench
