// SPDX-License-Identifier: MIT
// Scenario section `detection` (the collision study): how residuals are turned into alarms.
#pragma once

#include <Eigen/Core>

#include "scenario/scenario.h"
#include "scenario/study_section.h"

namespace armbench {

// detection: how residuals are turned into alarms (studies/collision/). Thresholds come from
// collision-free calibration runs (the scenario without its disturbances, seeds of their own),
// false alarms from further collision-free test runs: the scored run never sets its own
// threshold.
struct DetectionConfig {
  static constexpr const char* kPath = "detection";
  Eigen::VectorXd threshold;  // per joint [N m]; size 0 = from the calibration runs
  double quantile = 0.9999;   // of |estimate| over the calibration samples, per joint
  double spread = 0;          // > 0: threshold = spread x RMS of the calibration estimate instead
  double guard = 0.3;         // [s] after each event window, cut at the next event's onset
  int calibration_runs = 2;
  double calibration_duration = 0;  // [s] each; 0 = the scenario's duration
  int test_runs = 3;
  double test_duration = 0;    // [s] each; 0 = the scenario's duration
  double act_fraction = 0.1;   // a joint an event acts on: peak |tau_ext_j| >= this x the largest

  template <class Archive>
  void Serialize(Archive* a) {
    using R = ParamRule;
    a->Section(kPath, "collision detection from each observer's external-torque estimate");
    a->Visit("threshold", &threshold, Rule(R::kPositive).Derived(),
             "fixed alarm threshold per joint [N m]; default: from the calibration runs");
    a->Visit("quantile", &quantile, Rule(R::kUnitInterval),
             "threshold = this quantile of |estimate| over the collision-free calibration runs, "
             "per joint and observer");
    a->Visit("spread", &spread, Rule(R::kNonNegative),
             "> 0: threshold = spread x the RMS of the calibration estimate per joint (instead of "
             "quantile); 0 = quantile");
    a->Visit("guard", &guard, Rule(R::kNonNegative),
             "[s] after each event window in which an alarm still counts as its detection (cut "
             "at the next event's onset); neither event nor event-free time");
    a->Visit("calibration_runs", &calibration_runs, Rule(R::kNonNegativeInt).Max(1000),
             "collision-free runs (own seeds) the thresholds are set on; 0 only with threshold");
    a->Visit("calibration_duration", &calibration_duration, Rule(R::kNonNegative),
             "[s] of each calibration run; 0 = the scenario's duration");
    a->Visit("test_runs", &test_runs, Rule(R::kNonNegativeInt).Max(1000),
             "collision-free runs (own seeds) the false alarms are counted on; 0 = none");
    a->Visit("test_duration", &test_duration, Rule(R::kNonNegative),
             "[s] of each false-alarm test run; 0 = the scenario's duration");
    a->Visit("act_fraction", &act_fraction, Rule(R::kUnitInterval),
             "an event acts on joint j when its peak |tau_ext_j| is at least this fraction of its "
             "largest joint's: only alarms there detect it");
  }
  // A threshold or a calibration run; disturbances to detect when the document has the section.
  void Check(const SectionContext& c) const;
  bool WrittenFor(const Scenario& s) const { return !s.disturbances.empty(); }
};

// Its table entry (the collision study's StudyInfo::sections).
StudySection DetectionSection();

}  // namespace armbench
