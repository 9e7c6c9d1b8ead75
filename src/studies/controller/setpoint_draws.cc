// SPDX-License-Identifier: MIT
#include "studies/controller/setpoint_draws.h"

#include <random>

#include "core/error.h"
#include "model/arm_model.h"
#include "scenario/reference_check.h"

namespace armbench {
namespace {

// Uniform in [0, 1) from the top 53 bits: fully specified, unlike std::uniform_real_distribution.
double Unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

Eigen::VectorXd Draw(std::mt19937_64& rng, const Eigen::VectorXd& low,
                     const Eigen::VectorXd& high) {
  Eigen::VectorXd v(low.size());
  for (int j = 0; j < low.size(); ++j) v[j] = low[j] + (high[j] - low[j]) * Unit(rng);
  return v;
}

}  // namespace

void SetpointDraws::Check(const SectionContext& c) const {
  const Scenario& s = c.scenario;
  if (draws > 100000)
    throw InputError(c.file, "ensemble.setpoints.draws", "expected at most 100000 draws");
  for (int j = 0; j < s.n; ++j) {
    const std::string idx = "[" + std::to_string(j) + "]";
    if (q0_low[j] > q0_high[j])
      throw InputError(c.file, "ensemble.setpoints.q0_low" + idx,
                       "expected a lower bound <= q0_high" + idx);
    if (qd_low[j] > qd_high[j])
      throw InputError(c.file, "ensemble.setpoints.qd_low" + idx,
                       "expected a lower bound <= qd_high" + idx);
  }
  if (draws > 0 && s.reference.kind != "setpoint")
    throw InputError(c.file, "ensemble.setpoints.draws",
                     "expected reference.kind \"setpoint\" for setpoint draws, got \"" +
                         s.reference.kind + "\"");
  if (draws == 0) return;
  const std::string origin = c.file + ": model";
  const mjModel* plant = s.models->Get(s.model, origin).get();
  const ArmLayout layout = ResolveArm(plant, origin);
  CheckInsideJointRanges(qd_low, plant, layout.joint_names, c.file, "ensemble.setpoints.qd_low");
  CheckInsideJointRanges(qd_high, plant, layout.joint_names, c.file, "ensemble.setpoints.qd_high");
}

std::vector<MemberDraw> SetpointMemberDraws(const Scenario& s) {
  const SetpointDraws& d = SectionOf<SetpointDraws>(s);
  std::vector<MemberDraw> out;
  std::mt19937_64 rng(d.seed);
  for (int k = 0; k < d.draws; ++k) {
    MemberDraw m;
    m.q0 = Draw(rng, d.q0_low, d.q0_high);
    m.q_d = Draw(rng, d.qd_low, d.qd_high);
    out.push_back(std::move(m));
  }
  return out;
}

StudySection SetpointDrawsSection() {
  return DeclareStudySection<SetpointDraws>(&SetpointMemberDraws);
}

}  // namespace armbench
