// `armbench calibrate` as a study step: fits one nuisance parameter so that a
// statistic of the baseline observer matches a target (the paper's Table 2 row by default),
// then Table 2 at the fitted value with the held-out observer against the paper. The CLI
// (cli/cmd_calibrate.cc) only parses options and writes the result directory.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "scenario/scenario.h"
#include "studies/observer/calibration/fit.h"

namespace armbench::calibration {

struct CalibrateRequest {
  std::string parameter = "sensors.position.noise_std";
  std::string statistic = "rms";  // rms | max (baseline observer, mean over joints) or a path
  std::string target = "paper";   // paper | a number
  double low = 1e-6, high = 1e-2;
  int seeds = 8;
  int table_seeds = 32;  // 0 = no Table 2 at the fit
  int jobs = 1;
  bool quiet = false;  // no progress lines on stderr
};

struct CalibrationPlan {
  FitSpec spec;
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

}  // namespace armbench::calibration
