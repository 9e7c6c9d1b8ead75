// `armbench robustness SCENARIO`: which verdicts survive every scoring choice the paper does
// not fix: the observer study's (studies/observer/robustness/observer_robustness.h) or, for a
// controller-study scenario, the controller claims' (studies/controller/robustness/). Writes
// metrics.json and report.txt into --out (default results/robustness/<scenario name>/).
#include <cstdio>

#include "cli/cmd_calibrate.h"
#include "cli/option_checks.h"
#include "cli/study_output.h"
#include "core/error.h"
#include "studies/controller/robustness/controller_robustness.h"
#include "studies/observer/robustness/observer_robustness.h"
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

namespace {

int ControllerRobustnessCommand(const RobustnessArgs& a, const Scenario& s) {
  if (a.seeds > 0)
    throw InputError(s.file, "--seeds",
                     "a controller-study scenario scores its own runs (variants, and the draws of "
                     "ensemble.setpoints); --seeds applies to the observer study only");
  robustness::CheckControllerRobustnessScenario(s);
  std::unique_ptr<OutputDir> out = OpenStudyOutput(a.common, s, "robustness");
  if (!a.common.quiet)
    std::fprintf(stderr,
                 "armbench: robustness: controller claims under settling band x "
                 "synchronization measure x torque instants...\n");
  json metrics;
  metrics["name"] = s.name;
  const std::string text =
      robustness::ControllerRobustness(s, a.common.jobs, metrics["robustness"]);
  const int rc = FinishStudyOutput(*out, a.common, "metrics.json", metrics, text);
  // Every run's verdicts are written; a run that failed makes the command fail (exit 3).
  return rc == kExitOk && !metrics["robustness"]["failed_runs"].empty() ? kExitRunFailed : rc;
}

}  // namespace

int CommandRobustness(const RobustnessArgs& a) {
  Scenario s = LoadScenario(a.common.scenarios.at(0), a.common.sets, a.common.catalog);
  if (robustness::IsControllerStudy(s)) return ControllerRobustnessCommand(a, s);
  robustness::CheckRobustnessScenario(s);
  std::unique_ptr<OutputDir> out = OpenStudyOutput(a.common, s, "robustness");
  robustness::RobustnessSpec spec;
  spec.seeds = a.seeds > 0 ? a.seeds : 32;
  spec.first_seed = s.first_seed;
  spec.jobs = a.common.jobs;
  if (!a.common.quiet)
    std::fprintf(stderr, "armbench: robustness: %d replicates x 12 scoring choices...\n", a.seeds);
  json metrics;
  metrics["name"] = s.name;
  const std::string text = robustness::ObserverRobustness(s, spec, metrics["robustness"]);
  return FinishStudyOutput(*out, a.common, "metrics.json", metrics, text);
}

}  // namespace armbench
