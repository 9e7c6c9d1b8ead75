// SPDX-License-Identifier: MIT
// The unit of every number the engine writes into one run's metrics.json (runner/metrics.cc),
// part of the top-level "units" map so that a reader needs nothing else; each study adds the
// units of its own figures (StudyInfo::units, studies/study.h). Keys are field paths inside
// one run's metrics ("tracking.rms_error"); "*" stands for an observer id, a run label or a
// row index. In a variants or sweep result, the run keys apply to every runs.<label>.
#pragma once

#include <nlohmann/json.hpp>

namespace armbench {

// {field path: unit}. Units: "rad", "rad/s", "N m", "s", "rad s" (integral of an angle error),
// "%", "1" (a dimensionless fraction in [0, 1]), "count".
const nlohmann::json& MetricUnits();

}  // namespace armbench
