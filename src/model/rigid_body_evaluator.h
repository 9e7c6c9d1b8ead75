// SPDX-License-Identifier: MIT
// The rigid-body terms of one model, computed stage by stage and cached on the exact state they
// were computed at, so that asking twice at the same state (within a plugin, or from two plugins
// sharing this evaluator) costs nothing the second time.
//
//   stage       MuJoCo backend (the reference)        serial-chain backend
//   position    mj_kinematics + mj_comPos             SerialChainDynamics::Place
//   inertia     mj_crb  -> qM = M(q)                  composite-rigid-body M, dense
//   factor      mj_factorM -> qLD                     dense Cholesky L L^T
//   velocity    mj_comVel (at qd = 0: zeros)          nothing (Newton-Euler reads qd)
//   bias        mj_rne(flg_acc = 0)                   Newton-Euler at qdd = 0; at qd = 0 the
//                                                     gravity-only pass
//   each giving qfrc_bias = C(q, qd) qd + G(q).
//
// The serial-chain backend (model/serial_chain_dynamics.h) is what a run's plugins use when the
// model is a serial chain of hinges (both arms in models/; PreferredBackend); other models fall
// back to MuJoCo's stages. The two agree to rounding, not bitwise
// (tests/model/test_serial_chain_dynamics.cc).
//
// A stage is reused only when the state is bitwise identical (memcmp of the doubles) to the
// one it was computed at, so a cached answer is the very same number the computation would
// give: results do not depend on the caching. Never mj_forward (it would run mjcb_control).
//
// The model is a dynamics-only copy: its geoms and sites are dropped (ngeom = nsite =
// 0) because none of the stages above reads them while mj_kinematics would place each one in
// the world frame at every call. Body masses and inertias were fixed by the compiler, so
// dropping geoms afterwards changes no number (tests/runner/test_nominal_dynamics.cc compares M and
// the bias bitwise against an unstripped model).
//
// Counters: how many times each stage was actually computed (tests assert the per-tick cost).
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <vector>

#include "model/arm_model.h"
#include "model/serial_chain_dynamics.h"

namespace armbench {

// Who computes the stages. kMujoco: MuJoCo's own (mj_kinematics ... mj_rne), the reference.
// kSerialChain: model/serial_chain_dynamics.h, fixed-structure recursions for a serial chain of
// hinges; the same terms to rounding (not bitwise), several times cheaper. Same caching and
// counting either way (a placement counts as a position, the CRBA as an inertia, the
// Cholesky factorisation of the dense M as a factorisation, a Newton-Euler pass as a velocity
// and a bias).
enum class RigidBodyBackend { kMujoco, kSerialChain };

// The backend a run's plugins use for `model`: kSerialChain where it applies.
RigidBodyBackend PreferredBackend(const mjModel* model);

struct EvaluationCounts {   // (MuJoCo backend / serial-chain backend)
  long positions = 0;       // mj_kinematics + mj_comPos / Place
  long inertias = 0;        // mj_crb / composite-rigid-body M
  long factorisations = 0;  // mj_factorM / Cholesky
  long velocities = 0;      // mj_comVel / (nothing to compute)
  long biases = 0;          // mj_rne / Newton-Euler or gravity-only pass
};

class RigidBodyEvaluator {
 public:
  // Takes a model nobody else uses (it is stripped of geoms and sites). nq == nv required.
  explicit RigidBodyEvaluator(MjModelPtr model);
  // Shares a dynamics-only model (ModelCache, variant dynamics_only): only the scratch mjData
  // is this evaluator's own.
  explicit RigidBodyEvaluator(std::shared_ptr<const mjModel> dynamics_only_model,
                              RigidBodyBackend backend = RigidBodyBackend::kMujoco);
  RigidBodyEvaluator(const RigidBodyEvaluator&) = delete;
  RigidBodyEvaluator& operator=(const RigidBodyEvaluator&) = delete;

  int n() const { return n_; }
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  RigidBodyBackend backend() const {
    return chain_ ? RigidBodyBackend::kSerialChain : RigidBodyBackend::kMujoco;
  }

  // Each call returns true when it computed the stage, false when the cached one was valid.
  // Stages after the position stage require a preceding AtPosition (and Bias an AtVelocity).
  bool AtPosition(const double* q);
  bool EnsureInertia();
  bool EnsureFactor();
  bool AtVelocity(const double* qd);
  bool EnsureBias();
  // x = M^-1 y with the factorisation of the current position (EnsureFactor first).
  void SolveM(const double* y, double* x);
  // Writes M(q) of the current position as a dense n x n row-major array (EnsureInertia
  // first): mj_fullM of qM, or a copy of the serial chain's dense M.
  void CopyM(double* M) const;
  // C(q, qd) qd + G(q) of the current state (EnsureBias first).
  const double* bias() const { return chain_ ? chain_bias_.data() : data_->qfrc_bias; }

  const EvaluationCounts& counts() const { return counts_; }

 private:
  std::shared_ptr<const mjModel> model_;
  MjDataPtr data_;
  int n_;
  bool position_ = false, inertia_ = false, factor_ = false, velocity_ = false, bias_ = false;
  // kSerialChain only: the recursions, dense M, its Cholesky factor L (row-major, lower) and
  // the bias.
  std::unique_ptr<SerialChainDynamics> chain_;
  std::vector<double> chain_m_, cholesky_, chain_bias_;
  EvaluationCounts counts_;
};

}  // namespace armbench
