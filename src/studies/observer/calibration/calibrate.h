// SPDX-License-Identifier: MIT
// `armbench calibrate` as a study step: fits nuisance parameters (one, by a root per seed, or
// several, by least squares per seed) so that a statistic of the baseline observer matches a
// target (the paper's Table 2 row by default: its mean over joints, or the row entry by entry),
// then Table 2 at the fitted value with the held-out observer against the paper. The CLI
// (cli/cmd_calibrate.cc) only parses options and writes the result directory.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "studies/observer/calibration/fit.h"
#include "studies/observer/calibration/vector_fit.h"
#include "studies/study_commands.h"

namespace armbench::calibration {

using CalibrateRequest = armbench::CalibrateRequest;  // studies/study_commands.h

struct CalibrationPlan {
  bool vector = false;  // several unknowns or targets: VectorFitSpec (else one root per seed)
  FitSpec spec;
  VectorFitSpec vector_spec;
  std::string target_text;  // where the target comes from
  bool table = false;       // Table 2 at the fit (the 6-joint observer study with its pair)
};

// Validates the request against the scenario before anything runs or is written. Throws
// InputError (one line).
CalibrationPlan PlanCalibration(const Scenario& s, const CalibrateRequest& r);

// Fits and (when planned) tabulates; fills `result` (calibration.json without its invocation)
// and returns the report text. Throws InputError (a bracket that does not contain the
// target), RunFailed.
std::string RunCalibration(const Scenario& s, const CalibrateRequest& r,
                           const CalibrationPlan& plan, nlohmann::json& result);

// `armbench calibrate` (StudyInfo::calibrate): PlanCalibration now, RunCalibration when run.
StudyProcedure CalibrateCommand(const Scenario& s, const CalibrateRequest& r);

// Table 2 at the fitted settings (when planned) appended to `text` and to
// result["table2_at_fit"]; otherwise a note why not (when a table was asked for). `fitted_how`:
// how the fitted statistic was matched ("mean over joints", "per joint").
void AppendTableAtFit(const Scenario& s, const CalibrateRequest& r, const CalibrationPlan& plan,
                      const Settings& fitted, const std::string& fitted_how, std::string& text,
                      nlohmann::json& result);

}  // namespace armbench::calibration
