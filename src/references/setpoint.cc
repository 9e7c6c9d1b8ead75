// SPDX-License-Identifier: MIT
// A constant joint setpoint q_d (the controller paper's regulation task).
#include "references/setpoint.h"

namespace armbench {
namespace {

class Setpoint final : public Reference {
 public:
  explicit Setpoint(Eigen::VectorXd q) : q_(std::move(q)) {}
  void Evaluate(double, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd,
                Eigen::Ref<Eigen::VectorXd> qdd) const override {
    q = q_;
    qd.setZero();
    qdd.setZero();
  }
  bool IsSetpoint() const override { return true; }

 private:
  Eigen::VectorXd q_;
};

std::vector<ParamSpec> SetpointParams() {
  return {
      {"q", ParamKind::kVector, nullptr, ParamRule::kAny, "joint setpoint q_d [rad] (required)"}};
}

}  // namespace

std::unique_ptr<Reference> MakeSetpoint(Eigen::VectorXd q) {
  return std::make_unique<Setpoint>(std::move(q));
}

const ReferenceInfo& SetpointInfo() {
  static const ReferenceInfo info{
      "setpoint", "constant joint setpoint q_d", &SetpointParams,
      [](const ReferenceSetup&, const ParamValues& p) -> std::unique_ptr<Reference> {
        return MakeSetpoint(p.Vector("q"));
      }};
  return info;
}

}  // namespace armbench
