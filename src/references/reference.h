// Reference trajectories q_ref(t) with their first two derivatives. Evaluated once per control
// tick; no allocation.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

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

struct ReferenceInfo {
  const char* name;
  const char* summary;
  std::vector<ParamSpec> (*params)();
  std::unique_ptr<Reference> (*make)(int n, const ParamValues& params);
};

// The one table of reference kinds, sorted by name.
const std::vector<ReferenceInfo>& ReferenceRegistry();
const ReferenceInfo* FindReference(const std::string& name);
std::string ReferenceNames();

}  // namespace armbench
