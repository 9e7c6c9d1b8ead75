// SPDX-License-Identifier: MIT
// Regression against a golden file that survives a change of floating-point order.
//
// A golden file pins what a result's metrics.json says, with a tolerance per figure:
//   - results of an ensemble (metrics.json has "ensemble"): the mean of every figure over the
//     replicates, tolerance max(4 SE, 1e-6 |mean|, floor), SE the standard error over the
//     replicates when the golden file was written; verdicts and verdict counts exactly.
//   - single runs and variants (no replicates): every figure, tolerance max(1e-6 |value|, floor),
//     with floors for figures at chatter level (final error and overshoot 1e-5 rad, settling
//     and precision times 2 ms = two steps); verdicts exactly.
// `armbench check RESULT_DIR --against GOLDEN.json` and tools/regen_golden.sh / test_golden use
// these functions; a regression exits with kExitRegression.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace armbench {

inline constexpr int kExitRegression = 4;
inline constexpr double kGoldenStandardErrors = 4.0;
inline constexpr double kGoldenRelativeFloor = 1e-6;

// What a golden file pins, so that a result of something else is refused instead of compared
// figure by figure: {"scenario": name, "study": the scenario's report (from the result's
// scenario.json, when given), "seeds": seeds per run (1 without an ensemble), "replicates"}.
nlohmann::json GoldenIdentity(const nlohmann::json& metrics, const nlohmann::json& scenario);

// The golden document for a result's metrics.json; `identity` from GoldenIdentity.
nlohmann::json MakeGolden(const nlohmann::json& metrics, const std::string& about,
                          const nlohmann::json& identity = nlohmann::json());


// Every difference, one line each: "<path>: old <v>, new <v> (<relative change>), tolerance
// <t>" (or "missing", "verdict ..."). Empty when the result matches. Throws InputError (one
// line, both sides named) when the result is not one the golden file can judge: another
// scenario, study or seed count than its `identity` (GoldenIdentity), or, for golden files
// written without an identity, most of the pinned figures absent from the result.
std::vector<std::string> CheckGolden(const nlohmann::json& golden, const nlohmann::json& metrics,
                                     const nlohmann::json& identity,
                                     std::vector<std::string>* notes = nullptr);

}  // namespace armbench
