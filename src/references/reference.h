// SPDX-License-Identifier: MIT
// Reference trajectories q_ref(t) with their first two derivatives. Evaluated once per control
// tick; no allocation.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "model/arm_envelope.h"
#include "plugins/params.h"

namespace armbench {

class Reference {
 public:
  virtual ~Reference() = default;
  // q, qd, qdd have size n.
  virtual void Evaluate(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                        Eigen::Ref<Eigen::VectorXd> qdd) const = 0;
  // True for a constant setpoint (the controller study's metrics apply).
  virtual bool IsSetpoint() const { return false; }
};

// What a reference kind may size itself to, resolved once at load from the plant model.
struct ReferenceSetup {
  int n = 0;
  // [s]: the controller samples the reference once per period, so a reference may refuse what
  // that sampling cannot represent (InputError naming the field).
  double control_period = 0;
  ArmEnvelope arm;  // each joint's range centre, half-width and torque limit
};

struct ReferenceInfo {
  const char* name;
  const char* summary;
  std::vector<ParamSpec> (*params)();
  std::unique_ptr<Reference> (*make)(const ReferenceSetup& setup, const ParamValues& params);
};

// The setup of a run on model m (layout: ResolveArm of m).
ReferenceSetup MakeReferenceSetup(const mjModel* m, const ArmLayout& layout,
                                  double control_period);

// The one table of reference kinds, sorted by name.
const std::vector<ReferenceInfo>& ReferenceRegistry();
const ReferenceInfo* FindReference(const std::string& name);
std::string ReferenceNames();

}  // namespace armbench
