// SPDX-License-Identifier: MIT
// An observer's or controller's own model of the arm: rigid-body terms evaluated on private
// scratch storage (never the plant's mjData), plus the friction of eq. (2). The model may
// differ from the plant (another MJCF, scaled masses, other friction): observer paper, Remark 1.
//
// The rigid-body terms come from a RigidBodyEvaluator (model/rigid_body_evaluator.h), which
// computes each stage (kinematics, M, factorisation, bias) at most once per state. Plugins of
// one run whose nominal models are the same rigid body (same MJCF, same mass scale) share one
// evaluator (runner.cc), so the controller's M(q_meas) is the one the momentum observer
// already computed at the same q_meas in the same tick; the friction stays per plugin. Sharing
// changes no number: a stage is reused only at a bitwise identical state.
//
// Every query allocates nothing: scratch storage is sized once in the constructor. Evaluation
// uses the serial-chain recursions where the model is a chain of hinges (the runner's
// BuildNominal; model/serial_chain_dynamics.h), otherwise mj_kinematics, mj_comPos, mj_crb,
// mj_comVel and mj_rne only (never mj_forward, which would run the control callback again).
// NominalDynamics(MjModelPtr, ...) keeps MuJoCo's stages (the reference, bitwise).
#pragma once

#include <Eigen/Core>
#include <memory>

#include "model/arm_model.h"
#include "model/friction.h"
#include "model/rigid_body_evaluator.h"

namespace armbench {

class NominalDynamics {
 public:
  // A private evaluator over `model`.
  NominalDynamics(MjModelPtr model, FrictionParams friction);
  // An evaluator possibly shared with other plugins of the same run.
  NominalDynamics(std::shared_ptr<RigidBodyEvaluator> rigid_body, FrictionParams friction);
  NominalDynamics(const NominalDynamics&) = delete;
  NominalDynamics& operator=(const NominalDynamics&) = delete;

  int n() const { return n_; }
  const mjModel* model() const { return rigid_body_->model(); }
  const FrictionParams& friction() const { return friction_; }

  // M(q), dense n x n, including armature. M must be n x n.
  void MassMatrix(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::MatrixXd> M);
  // x = M(q)^-1 y, by the factorisation of M(q) (computed at most once per position).
  void SolveMass(const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> x);
  // G(q): gravity torque (the bias at zero velocity).
  void Gravity(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::VectorXd> g);
  // C(q, qd) qd + G(q): MuJoCo's qfrc_bias.
  void Bias(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
            Eigen::Ref<Eigen::VectorXd> bias);
  // Friction torque of the model: eq. (2) with this model's parameters, plus the MJCF joint
  // damping of the nominal model (dof_damping * qd), which is viscous friction too.
  void Friction(const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> f);
  // Observer paper eq. (3)/(A.2): g(q, qd) = -M^-1(q) (C(q, qd) qd + G(q) + f(qd)).
  // Also returns M(q) in M_out when non-null (it is computed anyway).
  void FreeAcceleration(const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Ref<const Eigen::VectorXd>& qd,
                        Eigen::Ref<Eigen::VectorXd> acc, Eigen::MatrixXd* M_out = nullptr);
  // The rigid-body stages this object's queries actually computed (a stage served by the
  // evaluator's cache, e.g. one another plugin computed at the same state, is not counted).
  // Tests divide by the number of ticks: at most one evaluation per state and tick.
  const EvaluationCounts& counts() const { return counts_; }

 private:
  void AtPosition(const Eigen::Ref<const Eigen::VectorXd>& q);
  void AtVelocity(const Eigen::Ref<const Eigen::VectorXd>& qd);
  void EnsureInertia();
  void EnsureFactor();
  void EnsureBias();

  std::shared_ptr<RigidBodyEvaluator> rigid_body_;
  FrictionParams friction_;
  int n_;
  Eigen::VectorXd zero_, work_;
  EvaluationCounts counts_;
};

}  // namespace armbench
