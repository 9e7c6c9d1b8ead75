// SPDX-License-Identifier: MIT
// Model and data apart (Pinocchio's Model/Data split): every MJCF a scenario names is
// compiled once and shared read-only as `const mjModel*`; each run and each plugin owns only
// its mjData. A model the engine needs in another form (the plant with the scenario's
// timestep, integrator and limits; a nominal model with scaled masses; the dynamics-only
// copy a RigidBodyEvaluator steps) is derived once from the compiled one with mj_copyModel
// and cached under (path, variant) as well.
//
// One cache serves the whole process (ProcessModelCache): every scenario loaded, its variant,
// sweep and replicate children (Scenario::models) and every plugin share it, so each MJCF is
// compiled once per process, e.g. er3.xml once for the 144 runs of the noise study. Lookups take
// a mutex (runs are prepared on several threads); the models handed out are immutable, so what
// a run computes does not depend on which thread compiled or derived them, or in what order.
// A file is keyed by its path and its modification stamp (size, mtime): a model file changed
// on disk is compiled again, never served stale.
#pragma once

#include <mujoco/mujoco.h>

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>
#include <utility>

#include "model/arm_model.h"

namespace armbench {

// How a cached model differs from the MJCF as compiled. The default is the MJCF itself.
struct ModelVariant {
  double mass_scale = 1.0;      // ScaleLinkMasses (a nominal model's mismatch)
  double armature_scale = 1.0;  // dof_armature x this (a nominal model's mismatch)
  bool dynamics_only = false;   // geoms and sites dropped (RigidBodyEvaluator)
  double timestep = 0;          // opt.timestep; 0 = as compiled
  int integrator = -1;          // opt.integrator (mjtIntegrator); -1 = as compiled
  bool ignore_limits = false;   // actuator ctrl/force limits switched off
  // mjDSBL_CONTACT where no geom pair can ever collide (model/contact_free.h): the plant.
  bool skip_impossible_contacts = false;

  auto Key() const {
    return std::make_tuple(mass_scale, armature_scale, dynamics_only, timestep, integrator,
                           ignore_limits, skip_impossible_contacts);
  }
};

class ModelCache {
 public:
  // The model at `path` in `variant`, compiled on first use. Errors (InputError) name `origin`
  // (the scenario file and field that named the model), as LoadMjcf's do.
  std::shared_ptr<const mjModel> Get(const std::string& path, const std::string& origin,
                                     const ModelVariant& variant = {});

  // How many times the MJCF file at `path` was compiled (tests: once per process).
  long Compilations(const std::string& path) const;

 private:
  using Key = std::tuple<std::string, std::string, decltype(ModelVariant{}.Key())>;
  mutable std::mutex mutex_;
  std::map<Key, std::shared_ptr<const mjModel>> models_;
  std::map<std::string, long> compilations_;
};

// The process's model cache. Not mutable global state in the forbidden sense: a cache of
// immutable compiled models behind a mutex, keyed by everything that determines them (path,
// file stamp, variant), so no result depends on what was loaded before; it only saves
// recompiling the same file. Created on first use (thread-safe function-local static).
std::shared_ptr<ModelCache> ProcessModelCache();

// A copy of `m` the caller owns (mj_copyModel). Throws nothing; ARMBENCH_DEMAND on failure.
MjModelPtr CopyModel(const mjModel* m);
// Drops geoms and sites (sizes only): the stages a RigidBodyEvaluator runs never read them.
void StripToDynamics(mjModel* m);

}  // namespace armbench
