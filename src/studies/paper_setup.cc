// SPDX-License-Identifier: MIT
#include "studies/paper_setup.h"

#include "scenario/model_files.h"

namespace armbench {

bool RunsModel(const Scenario& s, const char* sha256) {
  return !s.model.empty() && Sha256OfFile(s.model, s.file + ": model") == sha256;
}

std::string NotPaperSetupNote(const char* paper_model, const char* compared) {
  return std::string("not the paper's setup (the plant model is not ") + paper_model +
         " by content): no paper values or claims; the " + compared + " compared with each other";
}

nlohmann::json AsComparisons(const nlohmann::json& claims) {
  nlohmann::json out = claims;
  for (auto& c : out) {
    c["paper"] = "(not the paper's setup)";
    const std::string v = c.value("verdict", "");
    if (v == "reproduced") c["verdict"] = "holds";
    if (v == "not reproduced") c["verdict"] = "does not hold";
  }
  return out;
}

}  // namespace armbench
