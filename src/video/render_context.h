// One MuJoCo render context (mjrContext: meshes, textures, fonts, offscreen framebuffer) for one
// model. mjrContext uploads a specific model's assets, so side-by-side tracks of different
// models get one ModelRenderContext each; tracks sharing a model pointer share one.
#pragma once

#include <mujoco/mujoco.h>

#include "model/arm_model.h"

namespace armbench::video {

class ModelRenderContext {
 public:
  // Needs a current GL context (OsMesaContext). Copies `model` (the caller's stays untouched)
  // with its offscreen buffer sized width x height, makes the mjrContext and selects the
  // offscreen buffer. fontscale is an mjtFontScale. Throws std::runtime_error.
  ModelRenderContext(const mjModel* model, int width, int height, int fontscale);
  ~ModelRenderContext();
  ModelRenderContext(const ModelRenderContext&) = delete;
  ModelRenderContext& operator=(const ModelRenderContext&) = delete;

  const mjModel* source() const { return source_; }  // the caller's model (identity)
  const mjModel* model() const { return copy_.get(); }  // the copy all rendering uses
  const mjrContext* con() const { return &con_; }
  // Binds this context's offscreen framebuffer (call before rendering with it).
  void Select();

 private:
  const mjModel* source_;
  MjModelPtr copy_;
  mjrContext con_;
};

// Font scale for a frame height: characters stay readable without covering small frames.
int FontScaleForHeight(int height);

}  // namespace armbench::video
