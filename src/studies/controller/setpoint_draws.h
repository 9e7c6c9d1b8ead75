// SPDX-License-Identifier: MIT
// Scenario section ensemble.setpoints (the controller study): (q0, q_d) drawn uniformly per
// joint, from a seeded generator of its own; each draw is run with every seed of the ensemble.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "scenario/scenario.h"
#include "scenario/study_section.h"

namespace armbench {

struct SetpointDraws {
  static constexpr const char* kPath = "ensemble.setpoints";
  int draws = 0;  // 0 = none
  std::uint64_t seed = 1;
  Eigen::VectorXd q0_low, q0_high, qd_low, qd_high;

  template <class Archive>
  void Serialize(Archive* a) {
    using R = ParamRule;
    a->Section(kPath,
               "setpoint draws (controller study): q0 and q_d drawn uniformly per joint in the "
               "ranges");
    a->Visit("draws", &draws, Rule(R::kNonNegativeInt), "number of (q0, q_d) draws; 0 = none");
    a->Visit("seed", &seed, Rule(R::kNonNegativeInt), "seed of the draws' generator");
    a->Visit("q0_low", &q0_low, Rule().Fill(-kPiRad), "lower bound of q0 [rad]");
    a->Visit("q0_high", &q0_high, Rule().Fill(kPiRad), "upper bound of q0 [rad]");
    a->Visit("qd_low", &qd_low, Rule().Fill(-kPiRad), "lower bound of q_d [rad]");
    a->Visit("qd_high", &qd_high, Rule().Fill(kPiRad), "upper bound of q_d [rad]");
  }
  // At most 100000 draws, low <= high, a setpoint reference, q_d inside the joint ranges.
  void Check(const SectionContext& c) const;
  // Written where the document has an ensemble (as the ensemble section it belongs to).
  bool WrittenFor(const Scenario& s) const { return s.ensemble; }
};

// The draws, in order, from the section's own generator (StudySection::member_draws).
std::vector<MemberDraw> SetpointMemberDraws(const Scenario& s);

// Its table entry (the controller study's StudyInfo::sections).
StudySection SetpointDrawsSection();

}  // namespace armbench
