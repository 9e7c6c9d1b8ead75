// SPDX-License-Identifier: MIT
// The several-unknowns branch of `armbench calibrate` (calibrate.h): the least-squares fit per
// seed (vector_fit.h), its report (each unknown with its intervals, each target's residual,
// the degrees of freedom used, the measured coupling) and Table 2 at the fit.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "studies/observer/calibration/calibrate.h"

namespace armbench::calibration {

// Fills `result` (calibration.json without its invocation) and returns the report text. Throws
// InputError (a bracket that misses a target, a statistic of another length), RunFailed.
std::string RunVectorCalibration(const Scenario& s, const CalibrateRequest& r,
                                 const CalibrationPlan& plan, nlohmann::json& result);

}  // namespace armbench::calibration
