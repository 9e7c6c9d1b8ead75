// SPDX-License-Identifier: MIT
#include "studies/collision/detection_config.h"

#include "core/error.h"

namespace armbench {

void DetectionConfig::Check(const SectionContext& c) const {
  if (threshold.size() == 0 && calibration_runs == 0)
    throw InputError(c.file, "detection.calibration_runs",
                     "expected at least 1 collision-free calibration run when no fixed threshold "
                     "is given, got 0");
  if (c.scenario.disturbances.empty() && c.doc.contains("detection"))
    throw InputError(c.file, "detection", "expected disturbances to detect; this scenario has none");
}

StudySection DetectionSection() { return DeclareStudySection<DetectionConfig>(); }

}  // namespace armbench
