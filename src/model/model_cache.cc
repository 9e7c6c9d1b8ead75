// SPDX-License-Identifier: MIT
#include "model/model_cache.h"

#include <filesystem>

#include "core/error.h"
#include "model/contact_free.h"

namespace armbench {

MjModelPtr CopyModel(const mjModel* m) {
  MjModelPtr copy(mj_copyModel(nullptr, m));
  ARMBENCH_DEMAND(copy);
  return copy;
}

void StripToDynamics(mjModel* m) {
  // Sizes only: mj_makeData allocates no geom/site arrays; mj_deleteModel frees the model's
  // one buffer whatever the counts say. Body masses and inertias were fixed by the compiler.
  m->ngeom = 0;
  m->nsite = 0;
}

namespace {

// Size and modification time of the file ("" when it cannot be read: LoadMjcf then says why).
std::string FileStamp(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return "";
  const auto time = std::filesystem::last_write_time(path, ec);
  if (ec) return "";
  return std::to_string(size) + "@" + std::to_string(time.time_since_epoch().count());
}

}  // namespace

std::shared_ptr<ModelCache> ProcessModelCache() {
  static const std::shared_ptr<ModelCache> cache = std::make_shared<ModelCache>();
  return cache;
}

std::shared_ptr<const mjModel> ModelCache::Get(const std::string& path, const std::string& origin,
                                               const ModelVariant& variant) {
  const std::string stamp = FileStamp(path);
  std::lock_guard<std::mutex> lock(mutex_);
  const Key key{path, stamp, variant.Key()};
  auto found = models_.find(key);
  if (found != models_.end()) return found->second;
  const Key compiled_key{path, stamp, ModelVariant{}.Key()};
  auto compiled = models_.find(compiled_key);
  if (compiled == models_.end()) {
    MjModelPtr m = LoadMjcf(path, origin);  // throws before anything is cached
    ++compilations_[path];
    compiled = models_.emplace(compiled_key, std::shared_ptr<const mjModel>(std::move(m))).first;
  }
  if (compiled_key == key) return compiled->second;
  MjModelPtr m = CopyModel(compiled->second.get());
  if (variant.mass_scale != 1.0) ScaleLinkMasses(m.get(), variant.mass_scale);
  if (variant.armature_scale != 1.0)
    for (int i = 0; i < m->nv; ++i) m->dof_armature[i] *= variant.armature_scale;
  if (variant.timestep > 0) m->opt.timestep = variant.timestep;
  if (variant.integrator >= 0) m->opt.integrator = variant.integrator;
  if (variant.ignore_limits)
    for (int a = 0; a < m->nu; ++a) m->actuator_ctrllimited[a] = m->actuator_forcelimited[a] = 0;
  if (variant.dynamics_only) StripToDynamics(m.get());
  if (variant.skip_impossible_contacts) DisableCollisionWhereNothingCollides(m.get());
  return models_.emplace(key, std::shared_ptr<const mjModel>(std::move(m))).first->second;
}

long ModelCache::Compilations(const std::string& path) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = compilations_.find(path);
  return it == compilations_.end() ? 0 : it->second;
}

}  // namespace armbench
