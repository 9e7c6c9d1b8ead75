// SPDX-License-Identifier: MIT
// `armbench robustness SCENARIO`: which verdicts survive every scoring choice the paper does
// not fix, by the procedure of the scenario's study (StudyInfo::robustness). Writes
// metrics.json and report.txt into --out (default results/robustness/<scenario name>/).
#include <cstdio>

#include "cli/cmd_calibrate.h"
#include "cli/option_checks.h"
#include "cli/study_output.h"
#include "core/error.h"
#include "studies/study.h"

namespace armbench {
using nlohmann::json;

void AddRobustnessOptions(CLI::App* app, RobustnessArgs& a) {
  app->add_option("scenario", a.common.scenarios,
                  "observer-study scenario JSON file (a single run), or controller-study "
                  "scenario (variants, optionally setpoint draws)")
      ->required()
      ->expected(1);
  app->add_option("--seeds", a.seeds,
                  "observer study: replicates (default 32); a controller study's draws come from "
                  "its scenario")
      ->check(WholeNumberIn(1, 100000));
  AddStudyOptions(app, a.common, "robustness", "replicates in parallel threads");
  app->footer(
      "Example:\n"
      "  armbench robustness scenarios/er3_table2.json --seeds 32 --jobs 2\n"
      "  armbench robustness scenarios/arm3_all.json\n\n"
      "Exit codes: 0 ok, 2 bad input (nothing written), 3 a run failed or an output could not\n"
      "be written (the file is named), 1 internal error.\n");
}

int CommandRobustness(const RobustnessArgs& a) {
  Scenario s = LoadScenario(a.common.scenarios.at(0), a.common.sets, a.common.catalog);
  RobustnessRequest r;
  r.seeds = a.seeds;
  r.jobs = a.common.jobs;
  r.quiet = a.common.quiet;
  // The scenario's study checks it (nothing written on bad input) and runs its own procedure.
  const StudyProcedure procedure = StudyCommand(&StudyInfo::robustness, "robustness", s, r);
  std::unique_ptr<OutputDir> out = OpenStudyOutput(a.common, s, "robustness");
  json metrics;
  metrics["name"] = s.name;
  const StudyCommandResult result = procedure(metrics["robustness"]);
  const int rc = FinishStudyOutput(*out, a.common, "metrics.json", metrics, result.text);
  // Every run's verdicts are written; a run that failed makes the command fail (exit 3).
  return rc == kExitOk && result.runs_failed ? kExitRunFailed : rc;
}

}  // namespace armbench
