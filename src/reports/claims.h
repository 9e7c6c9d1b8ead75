// One entry of a claims ledger: the paper's claim, its number, ours, and the verdict. Both
// studies' reports build their ledgers from these and print them the same way.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace armbench {

inline nlohmann::json Claim(const std::string& id, const std::string& text,
                            const std::string& paper, const std::string& ours, bool holds) {
  return {{"id", id},
          {"claim", text},
          {"paper", paper},
          {"ours", ours},
          {"verdict", holds ? "reproduced" : "not reproduced"}};
}

// "  T1 [reproduced] claim\n      paper: ...\n      ours:  ...\n" for every entry.
inline std::string FormatClaims(const nlohmann::json& claims) {
  std::string s;
  for (const auto& c : claims) {
    s += "  " + c["id"].get<std::string>() + " [" + c["verdict"].get<std::string>() + "] " +
         c["claim"].get<std::string>() + "\n";
    s += "      paper: " + c["paper"].get<std::string>() +
         "\n      ours:  " + c["ours"].get<std::string>() + "\n";
  }
  return s;
}

}  // namespace armbench
