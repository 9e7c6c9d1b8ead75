// SPDX-License-Identifier: MIT
#include "cli/result_files.h"

#include "cli/portable_models.h"
#include "studies/result_tables.h"
#include "studies/study.h"

namespace armbench {

void AddResultFiles(StudyResult& result, const nlohmann::json& invocation,
                    const std::string& header, ResultTree& files) {
  result.metrics["invocation"] = invocation;  // how this result was made
  result.metrics["units"] = ResultUnits(result.metrics);
  files.Add("metrics.json", result.metrics.dump(2) + "\n");
  AddTableFiles(result.metrics, files);
  if (!result.report.empty()) files.Add("report.txt", header + result.report);
  MakeModelsPortable(files);
}

}  // namespace armbench
