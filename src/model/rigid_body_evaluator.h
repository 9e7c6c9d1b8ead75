// MuJoCo's rigid-body terms of one model on a private scratch mjData, computed stage by stage
// and cached on the exact state they were computed at, so that asking twice at the same state
// (within a plugin, or from two plugins sharing this evaluator) costs nothing the second time.
//
//   position stage   mj_kinematics + mj_comPos      depends on q only
//   inertia stage    mj_crb  -> qM = M(q)           depends on q only
//   factor stage     mj_factorM -> qLD              depends on q only
//   velocity stage   mj_comVel                      depends on q and qd (at qd = 0: zeros)
//   bias stage       mj_rne(flg_acc = 0)            qfrc_bias = C(q, qd) qd + G(q)
//
// A stage is reused only when the state is bitwise identical (memcmp of the doubles) to the
// one it was computed at, so a cached answer is the very same number the computation would
// give: results do not depend on the caching. Never mj_forward (it would run mjcb_control).
//
// The model is a dynamics-only copy: its geoms and sites are dropped (ngeom = nsite =
// 0) because none of the stages above reads them while mj_kinematics would place each one in
// the world frame at every call. Body masses and inertias were fixed by the compiler, so
// dropping geoms afterwards changes no number (tests/test_nominal_dynamics.cc compares M and
// the bias bitwise against an unstripped model).
//
// Counters: how many times each stage was actually computed (tests assert the per-tick cost).
#pragma once

#include <mujoco/mujoco.h>

#include <memory>

#include "model/arm_model.h"

namespace armbench {

struct EvaluationCounts {
  long positions = 0;       // mj_kinematics + mj_comPos
  long inertias = 0;        // mj_crb
  long factorisations = 0;  // mj_factorM
  long velocities = 0;      // mj_comVel
  long biases = 0;          // mj_rne
};

class RigidBodyEvaluator {
 public:
  // Takes a model nobody else uses (it is stripped of geoms and sites). nq == nv required.
  explicit RigidBodyEvaluator(MjModelPtr model);
  // Shares a dynamics-only model (ModelCache, variant dynamics_only): only the scratch mjData
  // is this evaluator's own.
  explicit RigidBodyEvaluator(std::shared_ptr<const mjModel> dynamics_only_model);
  RigidBodyEvaluator(const RigidBodyEvaluator&) = delete;
  RigidBodyEvaluator& operator=(const RigidBodyEvaluator&) = delete;

  int n() const { return n_; }
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }

  // Each call returns true when it computed the stage, false when the cached one was valid.
  // Stages after the position stage require a preceding AtPosition (and Bias an AtVelocity).
  bool AtPosition(const double* q);
  bool EnsureInertia();
  bool EnsureFactor();
  bool AtVelocity(const double* qd);
  bool EnsureBias();
  // x = M^-1 y with the factorisation of the current position (EnsureFactor first).
  void SolveM(const double* y, double* x);

  const EvaluationCounts& counts() const { return counts_; }

 private:
  std::shared_ptr<const mjModel> model_;
  MjDataPtr data_;
  int n_;
  bool position_ = false, inertia_ = false, factor_ = false, velocity_ = false, bias_ = false;
  EvaluationCounts counts_;
};

}  // namespace armbench
