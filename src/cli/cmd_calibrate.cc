// SPDX-License-Identifier: MIT
// `armbench calibrate SCENARIO`, by the procedure of the scenario's study (StudyInfo::calibrate;
// the observer study's fits one nuisance parameter so that a statistic of the baseline observer
// matches a target, the paper's Table 2 row by default, then tabulates at the fitted value).
// Writes calibration.json and report.txt into --out (default results/calibration/<scenario name>/);
// nothing on bad input.
#include <cmath>
#include <cstdio>

#include "cli/cmd_calibrate.h"
#include "cli/option_checks.h"
#include "cli/study_output.h"
#include "core/error.h"
#include "studies/study.h"

namespace armbench {
using nlohmann::json;

void AddCalibrateOptions(CLI::App* app, CalibrateArgs& a) {
  app->add_option("scenario", a.common.scenarios, "scenario JSON file (a single run)")
      ->required()
      ->expected(1);
  app->add_option("--parameter", a.parameters,
                  "numeric scenario field to fit, searched in log space (default "
                  "sensors.position.noise_std); PATH[] fits one value per joint of a per-joint "
                  "field; repeat for several fields")
      ->allow_extra_args(false);
  app->add_option("--statistic", a.statistic,
                  "rms | max (mean over joints of the baseline observer's torque error) or a "
                  "metrics.json path (a number, or an array: its mean); append [] for one "
                  "target per entry (rms[]: the baseline's per-joint RMS row)");
  app->add_option("--target", a.target,
                  "paper (the paper's Table 2 row of the baseline: its mean, or with [] the "
                  "row), a number, or NUMBER,NUMBER,... (one per entry)");
  app->add_option("--bracket", a.bracket,
                  "LOW,HIGH: search interval of the parameter, 0 < LOW < HIGH")
      ->expected(2)
      ->delimiter(',');
  app->add_option("--seeds", a.seeds, "seeds fitted one by one (default 8)")
      ->check(WholeNumberIn(1, 100000));
  app->add_option("--table-seeds", a.table_seeds,
                  "seeds of Table 2 at the fitted value (default 32; 0 = no table)")
      ->check(WholeNumberIn(0, 100000));
  AddStudyOptions(app, a.common, "calibration", "seeds fitted in parallel threads");
  app->footer(
      "Example:\n"
      "  armbench calibrate scenarios/er3_table2.json --seeds 8 --jobs 2\n"
      "    fits sensors.position.noise_std so that the linear observer's RMS torque error,\n"
      "    mean over joints, equals the paper's (3.631 N m); then Table 2 at the fit over\n"
      "    32 seeds with the STSMO (never fitted) against the paper.\n"
      "  armbench calibrate scenarios/er3_table2.json --parameter 'sensors.position.noise_std[]'\n"
      "      --statistic 'rms[]' --bracket 1e-5,3e-3 --seeds 8 --jobs 2\n"
      "    fits one angle noise per joint so that the linear observer's RMS row matches the\n"
      "    paper's joint by joint (Levenberg-Marquardt per seed), then the same Table 2.\n\n"
      "Exit codes: 0 ok, 2 bad input (unknown or non-numeric parameter or statistic, a target of\n"
      "the wrong length, more unknowns than targets, a bracket that does not contain a target;\n"
      "nothing written), 3 a run failed or an output could not be\n"
      "written (the file is named), 1 internal error.\n");
}

int CommandCalibrate(const CalibrateArgs& a) {
  if (!(a.bracket.size() == 2 && a.bracket[0] > 0 && a.bracket[1] > a.bracket[0] &&
        std::isfinite(a.bracket[1])))
    throw InputError("--bracket: expected LOW,HIGH with 0 < LOW < HIGH");
  const Scenario s = LoadScenario(a.common.scenarios.at(0), a.common.sets, a.common.catalog);
  CalibrateRequest r;
  r.parameters = a.parameters;
  r.statistic = a.statistic;
  r.target = a.target;
  r.low = a.bracket[0];
  r.high = a.bracket[1];
  r.seeds = a.seeds;
  r.table_seeds = a.table_seeds;
  r.jobs = a.common.jobs;
  r.quiet = a.common.quiet;
  // The scenario's study checks the request (nothing written on bad input) and fits.
  const StudyProcedure procedure = StudyCommand(&StudyInfo::calibrate, "calibration", s, r);
  std::unique_ptr<OutputDir> out = OpenStudyOutput(a.common, s, "calibration");
  json result;
  const StudyCommandResult fit = procedure(result);
  const int rc = FinishStudyOutput(*out, a.common, "calibration.json", result, fit.text);
  return rc == kExitOk && fit.runs_failed ? kExitRunFailed : rc;
}

}  // namespace armbench
