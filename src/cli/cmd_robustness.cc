// `armbench robustness SCENARIO`: which observer verdicts survive every scoring choice the
// paper does not fix (studies/observer/robustness/observer_robustness.h). Writes metrics.json and
// report.txt into --out (default results/robustness/<scenario name>/).
#include <cstdio>

#include "cli/cmd_calibrate.h"
#include "cli/option_checks.h"
#include "cli/study_output.h"
#include "core/error.h"
#include "studies/observer/robustness/observer_robustness.h"
#include "studies/study.h"

namespace armbench {
using nlohmann::json;

void AddRobustnessOptions(CLI::App* app, RobustnessArgs& a) {
  app->add_option("scenario", a.common.scenarios,
                  "observer-study scenario JSON file (a single run)")
      ->required()
      ->expected(1);
  app->add_option("--seeds", a.seeds, "replicates (default 32)")->check(WholeNumberIn(1, 100000));
  AddStudyOptions(app, a.common, "robustness", "replicates in parallel threads");
  app->footer(
      "Example:\n"
      "  armbench robustness scenarios/er3_table2.json --seeds 32 --jobs 2\n\n"
      "Exit codes: 0 ok, 2 bad input (nothing written), 3 a run failed.\n");
}

int CommandRobustness(const RobustnessArgs& a) {
  Scenario s = LoadScenario(a.common.scenarios.at(0), a.common.sets, a.common.catalog);
  robustness::CheckRobustnessScenario(s);
  std::unique_ptr<OutputDir> out = OpenStudyOutput(a.common, s, "robustness");
  robustness::RobustnessSpec spec;
  spec.seeds = a.seeds;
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
