// SPDX-License-Identifier: MIT
// report "none": no study. A sweep still gets the generic per-combination summary
// (studies/sweep_summary.h), which belongs to no paper; nothing is analysed per run.
#include "studies/study.h"
#include "studies/sweep_summary.h"

namespace armbench {
namespace {

std::string NoStudyReport(const Scenario& parent, const std::vector<ChildResult>& runs,
                          nlohmann::json& metrics, ResultTree& out) {
  if (parent.sweep.is_null()) return "";
  return SweepSummary(parent, runs, metrics, out);
}

}  // namespace

const StudyInfo& NoStudyInfo() {
  static const StudyInfo info{"none",  "no study: metrics only (a sweep gets its summary table)",
                              nullptr, "none",
                              nullptr, &NoStudyReport,
                              nullptr, nullptr,
                              nullptr, nullptr,
                              nullptr, {},
                              {},      {},
                              nullptr};
  return info;
}

}  // namespace armbench
