// SPDX-License-Identifier: MIT
// Claims ledgers: each entry is structured data (id, claim, rule, paper value, ours, verdict and,
// for claims judged over replicates or joints, counts of each verdict), formatted last. Both
// studies' reports build their ledgers from these and print them the same way.
//
// Verdicts of a single run are "reproduced" / "not reproduced" (a point estimate, one seed).
// Verdicts over replicates are three-valued (stats/verdict.h): "reproduced" when the 95 %
// interval of the paired difference lies wholly on the paper's side, "contradicted" when it lies
// wholly on the other side, "undecided" otherwise; a claim over several joints is reproduced when
// every joint is, contradicted when any joint is, undecided otherwise. Items whose replicates
// are bit-identical (one run repeated) are point estimates: counted by the side their one run
// lies on, with "point_estimates" saying how many, and the claim's verdict is then
// "point estimate (replicates identical)", never a decided one.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "stats/verdict.h"

namespace armbench {

struct ClaimRecord {
  std::string id, claim, rule, paper, ours;
  std::string verdict;
  bool has_counts = false;  // judged item by item (joints, draws) with three-valued verdicts
  stats::VerdictCounts counts;
  std::string counted;  // what the counts count: "joints", "draws", ...

  nlohmann::json ToJson() const {
    nlohmann::json j{
        {"id", id}, {"claim", claim}, {"paper", paper}, {"ours", ours}, {"verdict", verdict}};
    if (!rule.empty()) j["rule"] = rule;
    if (has_counts)
      j["counts"] = {{"reproduced", counts.reproduced},
                     {"undecided", counts.undecided},
                     {"contradicted", counts.contradicted},
                     {"of", counted}};
    if (has_counts && counts.point_estimates > 0)
      j["counts"]["point_estimates"] = counts.point_estimates;
    return j;
  }
};

// A single-run claim (point estimate).
inline nlohmann::json Claim(const std::string& id, const std::string& text,
                            const std::string& paper, const std::string& ours, bool holds) {
  ClaimRecord c;
  c.id = id, c.claim = text, c.paper = paper, c.ours = ours;
  c.verdict = holds ? "reproduced" : "not reproduced";
  return c.ToJson();
}

// A single-run claim whose rule is stated apart from the claim (which numbers are the paper's
// and which armbench's).
inline nlohmann::json Claim(const std::string& id, const std::string& text, const std::string& rule,
                            const std::string& paper, const std::string& ours, bool holds) {
  nlohmann::json j = Claim(id, text, paper, ours, holds);
  j["rule"] = rule;
  return j;
}

// A claim judged item by item with three-valued verdicts; the verdict is counts.Overall().
inline nlohmann::json CountedClaim(const std::string& id, const std::string& text,
                                   const std::string& rule, const std::string& paper,
                                   const std::string& ours, const stats::VerdictCounts& counts,
                                   const std::string& counted) {
  ClaimRecord c;
  c.id = id, c.claim = text, c.rule = rule, c.paper = paper, c.ours = ours;
  c.verdict = stats::VerdictName(counts.Overall());
  c.has_counts = true;
  c.counts = counts;
  c.counted = counted;
  return c.ToJson();
}

// "  T1 [reproduced] claim\n      rule: ...\n      paper: ...\n      ours:  ...\n" per entry,
// and, when any entry carries counts, a closing line with the number of claims per verdict
// (`tally` names what is counted: the paper's "claims", or "comparisons" beyond the paper).
inline std::string FormatClaims(const nlohmann::json& claims, const std::string& tally = "claims") {
  std::string s;
  bool counted = false;
  int r = 0, u = 0, c = 0, p = 0, other = 0;
  for (const auto& e : claims) {
    const std::string verdict = e["verdict"].get<std::string>();
    s += "  " + e["id"].get<std::string>() + " [" + verdict + "] " + e["claim"].get<std::string>() +
         "\n";
    if (e.contains("rule")) s += "      rule:  " + e["rule"].get<std::string>() + "\n";
    s += "      paper: " + e["paper"].get<std::string>() +
         "\n      ours:  " + e["ours"].get<std::string>() + "\n";
    if (e.contains("counts")) {
      counted = true;
      const auto& k = e["counts"];
      s += "      " + k["of"].get<std::string>() + ": " +
           std::to_string(k["reproduced"].get<int>()) + " reproduced, " +
           std::to_string(k["undecided"].get<int>()) + " undecided, " +
           std::to_string(k["contradicted"].get<int>()) + " contradicted" +
           (k.contains("point_estimates")
                ? " (" + std::to_string(k["point_estimates"].get<int>()) +
                      " of them point estimates: identical replicates are ONE run, counted by "
                      "the side it lies on, not decided)"
                : std::string()) +
           "\n";
    }
    r += verdict == "reproduced";
    u += verdict == "undecided";
    c += verdict == "contradicted";
    p += verdict == stats::VerdictName(stats::Verdict::kPointEstimate);
    other += verdict != "reproduced" && verdict != "undecided" && verdict != "contradicted" &&
             verdict != stats::VerdictName(stats::Verdict::kPointEstimate);
  }
  if (counted)
    s +=
        "  " + tally + ": " + std::to_string(r) + " reproduced, " + std::to_string(u) + " undecided, " +
        std::to_string(c) + " contradicted" +
        (p ? ", " + std::to_string(p) + " point estimates (replicates identical)" : std::string()) +
        (other ? ", " + std::to_string(other) + " other" : std::string()) + "\n";
  return s;
}

// The three-valued rule, printed once above a ledger judged over replicates.
inline std::string VerdictRuleText() {
  return "  rule: reproduced = the 95% Student-t interval of the paired difference (same replicate)"
         "\n        lies wholly on the paper's side; contradicted = wholly on the other side;"
         "\n        undecided = it contains the boundary. A claim over several joints (draws) is"
         "\n        reproduced when every one is, contradicted when any one is, else undecided.\n";
}

}  // namespace armbench
