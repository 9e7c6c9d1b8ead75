// SPDX-License-Identifier: MIT
// One MuJoCo render context (mjrContext: meshes, textures, fonts, offscreen framebuffer) for one
// model. mjrContext uploads a specific model's assets, so side-by-side tracks of different
// models get one ModelRenderContext each; tracks sharing a model pointer share one.
#pragma once

#include <mujoco/mujoco.h>

#include "model/arm_model.h"

namespace armbench::video {

// How much of the model's visual quality to keep. Software rendering (llvmpipe) of the ER3 at
// 640x480 costs, in CPU time per frame (all threads, measured on the 2-core dev machine):
// model quality (4x MSAA, two lights casting 4096^2 shadow maps, floor reflection) ~95 ms;
// no MSAA ~60 ms; no MSAA and one shadow-casting light at 1024^2 ~22 ms; no shadows ~12 ms.
enum class RenderQuality {
  kModel,  // as the model asks (stills: one frame, speed does not matter)
  kFast,   // clips: no multisampling, no floor reflection, only the first shadow-casting
           // light keeps its shadow, shadow map at most kFastShadowSize (FastShadowSize),
           // spheres, capsules and cylinders of at most kFastStacks stacks
};
constexpr int kFastShadowSize = 1024;
// Stacks (rings along the axis) of MuJoCo's built-in spheres, capsules and cylinders in clips:
// half of MuJoCo's default 16, which the vertex work per frame grows with (on llvmpipe, on the
// render thread). The ER3 at 640x480 changes in ~130 of 307200 pixels by more than 8 levels
// (the poles of its spheres and caps); the slices around the axis, which shape the outlines,
// stay.
constexpr int kFastStacks = 8;
// Texels of the shadow map per pixel of a tile's longer side that kFast keeps: a 640x480 tile's
// with kFastShadowSize (the shadow's edges look the same in a small tile and a large one).
constexpr double kShadowTexelsPerPixel = 1024.0 / 640;

// The shadow map size for clips whose largest tile has this longer side [px]: the smallest
// power of two with kShadowTexelsPerPixel, at most kFastShadowSize. Five tiles of a 640x480
// clip get 512: the depth pass of every tile fills a quarter of the texels.
int FastShadowSize(int tile_side);
// The shadow map of a context that draws no shadows.
constexpr int kUnusedShadowSize = 64;

class ModelRenderContext {
 public:
  // Needs a current GL context (OsMesaContext). Copies `model` (the caller's stays untouched)
  // with its offscreen buffer sized width x height and the visual quality reduced as asked,
  // makes the mjrContext and selects the offscreen buffer. fontscale is an mjtFontScale;
  // kFast maps shadows at most fast_shadow_size. A context that never draws shadows (the ghost
  // masks) keeps only a token shadow map (kUnusedShadowSize): at the model's quality a full one
  // is 4096^2 depth texels. Throws std::runtime_error.
  ModelRenderContext(const mjModel* model, int width, int height, int fontscale,
                     RenderQuality quality, int fast_shadow_size = kFastShadowSize,
                     bool draws_shadows = true);
  ~ModelRenderContext();
  ModelRenderContext(const ModelRenderContext&) = delete;
  ModelRenderContext& operator=(const ModelRenderContext&) = delete;

  const mjModel* source() const { return source_; }     // the caller's model (identity)
  const mjModel* model() const { return copy_.get(); }  // the copy all rendering uses
  const mjrContext* con() const { return &con_; }
  // Binds this context's offscreen framebuffer (call before rendering with it).
  void Select();
  // Remakes the context's fonts at this mjtFontScale (a small tile's panel needs a small font).
  void SetFontScale(int fontscale);

 private:
  const mjModel* source_;
  MjModelPtr copy_;
  mjrContext con_;
};

// Font scale for a frame height: characters stay readable without covering small frames (the
// largest a clip tries; a tile too small for its text gets a smaller one, FrameRenderer).
int FontScaleForHeight(int height);
// The next smaller mjtFontScale (50 -> 0: none).
int SmallerFontScale(int fontscale);

}  // namespace armbench::video
