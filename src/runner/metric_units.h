// The unit of every number in metrics.json, written into it as a top-level "units" map so that
// a reader needs nothing else. Keys are field paths inside one run's metrics ("tracking.rms_error")
// or inside the study report ("table2.max_error.linear", "report.kappa_g"); "*" stands for an
// observer id, a run label or a row index. In a variants or sweep result, the run keys apply to
// every runs.<label>.
#pragma once

#include <nlohmann/json.hpp>

namespace armbench {

// {field path: unit}. Units: "rad", "rad/s", "N m", "s", "rad s" (integral of an angle error),
// "%", "1" (a dimensionless fraction in [0, 1]), "count".
const nlohmann::json& MetricUnits();

}  // namespace armbench
