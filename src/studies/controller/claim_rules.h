// SPDX-License-Identifier: MIT
// The numbers in the controller claims' rules that are armbench's, not the paper's. The paper
// says SOFPD+S brings "all three joints" to q_d "at about 0.8 s" (simulation 2) and that
// LOPD+S's torque is "about 2 times or more" SOFPD+S's (simulation 1); it states neither a
// tolerance for "together" nor at which instants torques are compared. The report, metrics.json
// and the page name these as ours in each claim's rule.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace armbench::claim_rules {

// C3: "together" = settling spread <= this fraction of the slowest joint's settling time.
inline constexpr double kC3SpreadFraction = 0.25;
// C2: "about twice or more" = LOPD+S / SOFPD+S torque ratio >= this on every joint.
inline constexpr double kC2TorqueFactor = 2.0;

// The lambda of eq. (12) when the coupled error scores synchronization: the paper's SOFPD+S
// value (section 4), the same for every controller so that the measure compares the laws'
// motions and not their gains.
inline constexpr double kCoupledErrorLambda = 0.2;

// a slower (less synchronized) than b; null (never settled) is the slowest.
inline bool Worse(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_null()) return !b.is_null();
  return !b.is_null() && a.get<double>() > b.get<double>();
}

// C3's rule on one criterion's spread and slowest settling time.
inline bool SettlesTogether(const nlohmann::json& spread, const nlohmann::json& slowest) {
  return !spread.is_null() && !slowest.is_null() &&
         spread.get<double>() <= kC3SpreadFraction * slowest.get<double>();
}

// A claim over setpoint draws: reproduced = holds on every draw; contradicted = the 95 % Wilson
// interval of the fraction lies wholly below 1/2; undecided otherwise.
inline const char* DrawsVerdict(int holds, int total, double wilson_high) {
  return holds == total ? "reproduced" : wilson_high < 0.5 ? "contradicted" : "undecided";
}

}  // namespace armbench::claim_rules
