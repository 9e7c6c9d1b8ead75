// An observer's or controller's own model of the arm: rigid-body terms from MuJoCo evaluated
// on a private scratch mjData (never the plant's), plus the friction of eq. (2). The model may
// differ from the plant (another MJCF, scaled masses, other friction): observer paper, Remark 1.
//
// Every query allocates nothing: scratch storage is sized once in the constructor. Evaluation
// uses mj_kinematics, mj_comPos, mj_crb, mj_comVel and mj_rne only (never mj_forward, which
// would run the control callback again).
#pragma once

#include <Eigen/Core>

#include "model/arm_model.h"
#include "model/friction.h"

namespace armbench {

class NominalDynamics {
 public:
  NominalDynamics(MjModelPtr model, FrictionParams friction);
  NominalDynamics(const NominalDynamics&) = delete;
  NominalDynamics& operator=(const NominalDynamics&) = delete;

  int n() const { return n_; }
  const mjModel* model() const { return model_.get(); }
  const FrictionParams& friction() const { return friction_; }

  // M(q), dense n x n, including armature. M must be n x n.
  void MassMatrix(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::MatrixXd> M);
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
  // out = M(q)^-1 y using MuJoCo's sparse factorisation, at the q of the last call to
  // MassMatrix / FreeAcceleration.
  void SolveM(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> out);

 private:
  void SetState(const Eigen::Ref<const Eigen::VectorXd>& q,
                const Eigen::Ref<const Eigen::VectorXd>& qd);
  void Inertia();  // mj_crb + mj_factorM at the current scratch state

  MjModelPtr model_;
  MjDataPtr data_;
  FrictionParams friction_;
  int n_;
  Eigen::VectorXd work_, work2_;
};

}  // namespace armbench
